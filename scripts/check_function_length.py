#!/usr/bin/python3
"""Lists the C++ functions under src/ longer than a limit (default 120 lines, signature to closing brace).

A function is a brace block at namespace or class scope whose header looks like a definition (a parameter list,
then qualifiers, a trailing return type or a constructor's initializer list); lambdas and blocks inside it count
towards it. Test macros (TEST, TEST_F) are functions too. Comments, string and character literals are ignored.

Usage: check_function_length.py [--limit N] [--junit RESULT.xml] [DIR ...]   (default DIR: REPO/src)
Exit status 1 when a function is longer than the limit; each offender is printed as path:line name (lines).
"""
import argparse
import os
import re
import sys
from xml.sax.saxutils import escape, quoteattr

SCOPE_WORDS = ('namespace', 'class', 'struct', 'union', 'enum', 'extern')
CONTROL_WORDS = {'if', 'for', 'while', 'switch', 'catch', 'do', 'else', 'try', 'return', 'sizeof', 'decltype'}


def strip_code(text):
    """`text` with comments, string and char literals blanked (newlines kept, so line numbers stay)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(')' + m.group(1) + '"', i)
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r'[^\n]', ' ', text[i + 2:j]))
            i = j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(c + re.sub(r'[^\n]', ' ', text[i + 1:j]) + c)
            i = j + 1
        elif c == '#' and (i == 0 or text[i - 1] == '\n'):
            j = i
            while True:  # preprocessor line, with continuations
                k = text.find('\n', j)
                if k < 0:
                    j = n
                    break
                if text[k - 1] == '\\':
                    j = k + 1
                    continue
                j = k
                break
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return ''.join(out)


def looks_like_function(header):
    header = ' '.join(header.split())
    if not header or header.startswith(SCOPE_WORDS) or '(' not in header:
        return False
    if re.search(r'(^|[^\w])(=|return)\s*[^=]*$', header) and not re.search(r'\)\s*(const\s*)?=\s*default', header):
        # "x = {", "= [..](..) {" (a lambda initialiser) are not definitions
        if re.search(r'[^=!<>]=[^=]', header.split('(')[0]) or header.rstrip().endswith('='):
            return False
    first = re.match(r'[A-Za-z_]\w*', header)
    if first and first.group(0) in CONTROL_WORDS:
        return False
    # ") {", ") const {", ") override {", ") -> T {", "): a_(x), b_{y} {"
    return bool(re.search(r'\)\s*(const|noexcept|override|final|mutable|&|&&|->[^{;]*|\s)*$', header) or
                re.search(r'\)\s*:\s*[\w:<>]+\s*[({]', header))


def function_name(header):
    before = header.split('(')[0].split()
    return before[-1] if before else '?'


def functions(path):
    """(name, first line, line count) of every function defined in the file at namespace or class scope."""
    with open(path, errors='replace') as f:
        code = strip_code(f.read())
    result = []
    stack = []  # 'scope', 'function' or 'block'
    header_start = 0
    function_start = None
    for i, c in enumerate(code):
        if c in ';':
            if not any(kind == 'function' for kind, _ in stack):
                header_start = i + 1
        elif c == '{':
            inside_function = any(kind == 'function' for kind, _ in stack)
            header = code[header_start:i]
            if inside_function:
                stack.append(('block', i))
            elif header.strip().startswith(SCOPE_WORDS) or re.match(r'\s*(template\s*<.*>\s*)?(class|struct|union|enum)\b',
                                                                     ' '.join(header.split())):
                stack.append(('scope', i))
                header_start = i + 1
            elif looks_like_function(header):
                name_offset = header_start + len(header) - len(header.lstrip())
                stack.append(('function', i))
                function_start = (function_name(' '.join(header.split())), code.count('\n', 0, name_offset) + 1)
            else:
                stack.append(('block', i))
        elif c == '}':
            if not stack:
                continue
            kind, _ = stack.pop()
            if kind == 'function':
                name, first = function_start
                last = code.count('\n', 0, i) + 1
                result.append((name, first, last - first + 1))
            if not any(k == 'function' for k, _ in stack):
                header_start = i + 1
    return result


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--limit', type=int, default=120)
    parser.add_argument('--junit')
    parser.add_argument('dirs', nargs='*', default=[os.path.join(here, 'src')])
    args = parser.parse_args()
    offenders, count = [], 0
    for top in args.dirs:
        for root, _, files in os.walk(top):
            for name in sorted(files):
                if not name.endswith(('.cpp', '.cc', '.h', '.hpp')):
                    continue
                path = os.path.join(root, name)
                for function, line, length in functions(path):
                    count += 1
                    if length > args.limit:
                        offenders.append('%s:%d %s (%d lines)' % (os.path.relpath(path, here), line, function, length))
    if args.junit:
        cases = ['  <testcase classname="function_length" name="functions_%d"/>' % count]
        cases += ['  <testcase classname="function_length" name=%s><failure message=%s>%s</failure></testcase>' %
                  (quoteattr(o.split(' ')[0]), quoteattr('longer than %d lines' % args.limit), escape(o))
                  for o in offenders]
        os.makedirs(os.path.dirname(os.path.abspath(args.junit)), exist_ok=True)
        with open(args.junit, 'w') as f:
            f.write('<?xml version="1.0" encoding="utf-8"?>\n<testsuite name="function_length" tests="%d" '
                    'failures="%d" errors="0">\n%s\n</testsuite>\n' % (len(cases), len(offenders), '\n'.join(cases)))
    for offender in offenders:
        print('function longer than %d lines: %s' % (args.limit, offender), file=sys.stderr)
    print('%d functions, %d longer than %d lines' % (count, len(offenders), args.limit))
    return 1 if offenders else 0


if __name__ == '__main__':
    sys.exit(main())
