#!/usr/bin/python3
"""Dependency audit: everything the project uses that a Debian package provides must be in deps/debian-packages.txt.

A machine that happens to have extra packages installed must not hide a missing install step (issue 8). The audit
collects what the project's tracked files use:
  - Python modules imported by every Python file (scripts, nodes, tests), and the message packages that the
    generated coactive_msgs Python modules import (read from the .msg / .srv files, so no build is needed);
  - every find_package (catkin COMPONENTS included) and pkg_check_modules of the CMakeLists;
  - every header included by the C++ sources;
  - every executable the scripts, the Makefile, the launch / rostest files and the C++ tests start;
  - every ROS package a launch file names (pkg="...", $(find ...)).
Each is mapped to the Debian package that provides it on this machine (dpkg -S), which must be in the list. Exempt:
the standard library, the project's own modules and packages, and packages that Debian installs everywhere
(Essential: yes or Priority: required). Something used but not installed at all is a failure too (the list cannot
provide it, or it would be installed by now).

Usage: audit_deps.py [--list FILE] [--repo DIR] [--junit RESULT.xml] [--verbose]
Exit status: 0 when everything is covered, 1 when something is missing (each culprit on stderr), 2 on usage errors.
"""
import argparse
import ast
import collections
import os
import re
import shutil
import subprocess
import sys
from xml.sax.saxutils import escape, quoteattr

SYSTEM_PATH = '/usr/bin:/bin:/usr/sbin:/sbin'
# Packages of the compiler toolchain are provided by build-essential (its hard dependencies): a header of libc or
# libstdc++ counts as covered when build-essential is listed.
TOOLCHAIN = {'libc6-dev', 'libstdc++-12-dev', 'linux-libc-dev', 'libgcc-12-dev', 'libcrypt-dev', 'gcc-12', 'g++-12',
             'cpp-12', 'libc-dev-bin'}
SHELL_WORDS = {
    'if', 'then', 'else', 'elif', 'fi', 'for', 'in', 'do', 'done', 'while', 'until', 'case', 'esac', 'function',
    'cd', 'echo', 'set', 'export', 'source', '.', 'exit', 'return', 'local', 'read', 'shift', 'shopt', 'eval',
    'exec', 'trap', 'wait', 'printf', 'test', '[', '[[', ']]', 'true', 'false', 'declare', 'unset', 'break',
    'continue', ':', 'command', 'type', 'time', '{', '}', '(', ')', '!', 'then', 'sudo_cmd', 'builtin',
}
PY_SPAWN = {'run', 'call', 'check_call', 'check_output', 'Popen', 'execvp', 'execv', 'execlp', 'spawnvp', 'which'}


class Need(object):
    """One thing the project uses, with where it is used."""

    def __init__(self, kind, name):
        self.kind, self.name = kind, name
        self.where = []

    def label(self):
        return '%s %s' % (self.kind, self.name)

    def used_in(self, limit=3):
        shown = sorted(set(self.where))
        text = ', '.join(shown[:limit])
        return text + (' and %d more' % (len(shown) - limit) if len(shown) > limit else '')


class Needs(object):
    def __init__(self):
        self.items = collections.OrderedDict()

    def add(self, kind, name, where):
        key = (kind, name)
        if key not in self.items:
            self.items[key] = Need(kind, name)
        self.items[key].where.append(where)

    def __iter__(self):
        return iter(self.items.values())


def tracked_files(repo):
    """The repository's files (git ls-files), or every file outside the build trees when git is unavailable."""
    try:
        out = subprocess.run(['git', '-C', repo, 'ls-files', '-z'], check=True, capture_output=True).stdout
        names = [n for n in out.decode().split('\0') if n]
        return [n for n in names if os.path.isfile(os.path.join(repo, n)) and not os.path.islink(os.path.join(repo, n))]
    except (OSError, subprocess.CalledProcessError):
        result = []
        for top, dirs, files in os.walk(repo):
            rel = os.path.relpath(top, repo)
            dirs[:] = [d for d in dirs if d not in ('.git', 'build', 'devel', 'install', '__pycache__')
                       and not (rel == '.' and d == 'catkin_ws')]
            result += [os.path.normpath(os.path.join(rel, f)) for f in files]
        return result


def is_python(repo, name):
    if name.endswith('.py'):
        return True
    if '.' in os.path.basename(name):
        return False
    try:
        with open(os.path.join(repo, name), 'rb') as f:
            first = f.readline(200)
    except OSError:
        return False
    return first.startswith(b'#!') and b'python' in first


def own_names(repo, files):
    """Python modules and ROS packages of the project itself (exempt)."""
    modules, packages = set(), set()
    for name in files:
        base = os.path.basename(name)
        if base.endswith('.py'):
            modules.add(base[:-3])
        if base == '__init__.py':
            modules.add(os.path.basename(os.path.dirname(name)))
        if base == 'package.xml':
            with open(os.path.join(repo, name)) as f:
                match = re.search(r'<name>\s*([^<\s]+)\s*</name>', f.read())
            if match:
                packages.add(match.group(1))
    return modules, packages | modules


def first_word(command):
    """The program a shell command line starts (after variable assignments), or None."""
    for word in command.strip().split():
        if re.match(r'^[A-Za-z_][A-Za-z0-9_]*=', word):
            continue
        word = word.strip('"\'')
        if not word or word.startswith('$') or word.startswith('-'):
            return None
        return word
    return None


def add_command(needs, command, where):
    word = first_word(command)
    if not word or word in SHELL_WORDS or not re.match(r'^[A-Za-z0-9_./+-]+$', word):
        return
    if '/' in word and not word.startswith(('/usr/', '/bin/', '/sbin/')):
        return  # a program of the project itself (a script, a built binary)
    needs.add('executable', word, where)


# ---------------------------------------------------------------------------------------------------------------
# Collectors

def collect_python(repo, name, needs, own_modules):
    path = os.path.join(repo, name)
    with open(path, 'rb') as f:
        source = f.read()
    try:
        tree = ast.parse(source, filename=name)
    except SyntaxError as error:
        needs.add('unparsable python file', name, '%s:%s' % (name, error.lineno))
        return
    for node in ast.walk(tree):
        modules = []
        if isinstance(node, ast.Import):
            modules = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            modules = [node.module]
        for module in modules:
            top = module.split('.')[0]
            if top in sys.stdlib_module_names or top == '__future__' or top in own_modules:
                continue
            needs.add('python module', top, '%s:%d' % (name, node.lineno))
        if isinstance(node, ast.Call):
            func = node.func
            fname = func.attr if isinstance(func, ast.Attribute) else func.id if isinstance(func, ast.Name) else ''
            if fname not in PY_SPAWN or not node.args:
                continue
            arg = node.args[0]
            where = '%s:%d' % (name, node.lineno)
            if isinstance(arg, (ast.List, ast.Tuple)) and arg.elts and isinstance(arg.elts[0], ast.Constant) \
                    and isinstance(arg.elts[0].value, str):
                needs.add('executable', os.path.basename(arg.elts[0].value), where)
            elif isinstance(arg, ast.Constant) and isinstance(arg.value, str):
                add_command(needs, arg.value, where)


def collect_messages(repo, name, needs, own_packages):
    """Message packages the generated Python (and C++) code of a .msg / .srv imports."""
    path = os.path.join(repo, name)
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.split('#', 1)[0].strip()
            if not line or line == '---':
                continue
            words = line.split()
            if len(words) < 2 or '=' in line:
                continue
            field_type = re.sub(r'\[\d*\]$', '', words[0])
            package = 'std_msgs' if field_type == 'Header' else field_type.split('/')[0] if '/' in field_type else None
            if package and package not in own_packages:
                needs.add('python module', package, '%s:%d (generated Python)' % (name, number))
    needs.add('python module', 'genpy', name + ' (generated Python)')


CMAKE_KEYWORDS = {'REQUIRED', 'QUIET', 'COMPONENTS', 'OPTIONAL_COMPONENTS', 'CONFIG', 'MODULE', 'NO_MODULE',
                  'EXACT', 'NO_POLICY_SCOPE', 'GLOBAL', 'IMPORTED_TARGET'}


def collect_cmake(repo, name, needs, own_packages):
    with open(os.path.join(repo, name)) as f:
        text = re.sub(r'#[^\n]*', '', f.read())
    for match in re.finditer(r'find_package\s*\(([^)]*)\)', text, re.IGNORECASE):
        words = match.group(1).split()
        if not words:
            continue
        where = '%s:%d' % (name, text.count('\n', 0, match.start()) + 1)
        package = words[0]
        if package not in own_packages:
            needs.add('cmake package', package, where)
        if 'COMPONENTS' in words and package == 'catkin':
            for component in words[words.index('COMPONENTS') + 1:]:
                if component not in CMAKE_KEYWORDS and not component.startswith('$') and component not in own_packages:
                    needs.add('cmake package', component, where)
    for match in re.finditer(r'pkg_check_modules\s*\(([^)]*)\)', text, re.IGNORECASE):
        where = '%s:%d' % (name, text.count('\n', 0, match.start()) + 1)
        for module in match.group(1).split()[1:]:
            if module not in CMAKE_KEYWORDS:
                needs.add('pkg-config module', re.split(r'[<>=]', module)[0], where)


def collect_cpp(repo, name, needs, own_packages):
    with open(os.path.join(repo, name), errors='replace') as f:
        text = f.read()
    for match in re.finditer(r'^\s*#\s*include\s*<([^>]+)>', text, re.MULTILINE):
        header = match.group(1)
        if header.split('/')[0] in own_packages:
            continue
        needs.add('header', header, '%s:%d' % (name, text.count('\n', 0, match.start()) + 1))
    if not re.search(r'\b(popen|system|execvp|execv|execlp)\s*\(', text):
        return
    # Commands these files start: string literals on lines that build or run a command line.
    for number, line in enumerate(text.splitlines(), 1):
        if not re.search(r'command|popen|system\s*\(|exec[lv]p?\s*\(|spawn\s*\(', line):
            continue
        for match in re.finditer(r'"([A-Za-z_][A-Za-z0-9_.-]*)( [^"]*)?"', line):
            word = match.group(1)
            if shutil.which(word, path=SYSTEM_PATH) and word not in SHELL_WORDS:
                needs.add('executable', word, '%s:%d' % (name, number))


def expand_make_variables(lines):
    """The Makefile's lines with $(VAR) / ${VAR} of its own simple variable definitions expanded (recursively)."""
    values = {}
    for line in lines:
        match = re.match(r'^(?:export\s+)?([A-Za-z_][A-Za-z0-9_]*)\s*[:?]?=\s*(.*)$', line)
        if match:
            values[match.group(1)] = match.group(2)

    def expand(text, depth=0):
        if depth > 10:
            return text
        return re.sub(r'\$[({]([A-Za-z_][A-Za-z0-9_]*)[)}]',
                      lambda m: expand(values[m.group(1)], depth + 1) if m.group(1) in values else m.group(0), text)

    def function_calls_to_words(text):
        # What is left of $(...) after expansion is a make function ($(abspath ...)) or an unknown variable: a word
        # to make, never a command. $$ is a literal $ for the shell.
        while True:
            replaced = re.sub(r'(?<!\$)\$\([^()$]*\)', 'MAKEWORD', text)
            if replaced == text:
                return replaced.replace('$$', '$')
            text = replaced
    return [function_calls_to_words(expand(line)) for line in lines]


def collect_shell(repo, name, needs):
    with open(os.path.join(repo, name)) as f:
        lines = f.read().splitlines()
    recipe = name == 'Makefile' or name.endswith('.mk')
    if recipe:
        lines = expand_make_variables(lines)
    for number, line in enumerate(lines, 1):
        if recipe:
            if not line.startswith('\t'):
                continue
            line = line.lstrip('\t@-')
        stripped = line.split(' #', 1)[0].strip()
        if not stripped or stripped.startswith('#'):
            continue
        for part in re.split(r'&&|\|\||[|;]|\$\(|`|\bthen\b|\bdo\b|\belse\b', stripped):
            add_command(needs, part, '%s:%d' % (name, number))


def collect_launch(repo, name, needs, own_packages):
    import xml.etree.ElementTree as ElementTree
    path = os.path.join(repo, name)
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as error:
        needs.add('unparsable launch file', name, '%s: %s' % (name, error))
        return
    for element in root.iter():
        where = '%s <%s>' % (name, element.tag)
        if element.tag in ('node', 'test') and element.get('pkg') and element.get('type'):
            if element.get('pkg') not in own_packages:
                needs.add('ros node', '%s/%s' % (element.get('pkg'), element.get('type')), where)
        for attribute in ('value', 'default', 'launch-prefix', 'args', 'command'):
            value = element.get(attribute)
            if not value:
                continue
            for package in re.findall(r'\$\(find\s+([^)\s]+)\)', value):
                if package not in own_packages:
                    needs.add('ros package', package, where)
            word = first_word(value)
            if word and ' ' in value.strip() and '$(' not in word and shutil.which(word, path=SYSTEM_PATH) \
                    and word not in SHELL_WORDS:
                needs.add('executable', word, where)
        for package in re.findall(r'\$\(find\s+([^)\s]+)\)', element.get('file', '')):
            if package not in own_packages:
                needs.add('ros package', package, where)


def collect(repo):
    files = tracked_files(repo)
    own_modules, own_packages = own_names(repo, files)
    needs = Needs()
    for name in files:
        base = os.path.basename(name)
        if name.startswith('results/'):
            continue
        if is_python(repo, name):
            collect_python(repo, name, needs, own_packages)
        elif base.endswith(('.msg', '.srv', '.action')):
            collect_messages(repo, name, needs, own_packages)
        elif base == 'CMakeLists.txt' or base.endswith('.cmake'):
            collect_cmake(repo, name, needs, own_packages)
        elif base.endswith(('.cpp', '.cc', '.h', '.hpp')):
            collect_cpp(repo, name, needs, own_packages)
        elif base.endswith('.sh') or base == 'Makefile' or name.startswith('.ci/'):
            collect_shell(repo, name, needs)
        elif base.endswith(('.launch', '.test')):
            collect_launch(repo, name, needs, own_packages)
    return needs


# ---------------------------------------------------------------------------------------------------------------
# Mapping to Debian packages

class DpkgFiles(object):
    """Which installed package owns which file, read once from dpkg's database (/var/lib/dpkg/info/*.list; what
    dpkg -S searches, without one scan of the database per pattern)."""

    def __init__(self, info_dir='/var/lib/dpkg/info'):
        self.by_basename = collections.defaultdict(list)
        for entry in os.listdir(info_dir):
            if not entry.endswith('.list'):
                continue
            package = entry[:-5].split(':')[0]
            with open(os.path.join(info_dir, entry), errors='replace') as f:
                for line in f:
                    path = line.rstrip('\n')
                    if path and path != '/.':
                        self.by_basename[os.path.basename(path)].append((path, package))

    def search(self, pattern):
        """Packages owning a file that equals an absolute `pattern`, or that matches a glob `pattern` whose last
        component is a plain file name."""
        import fnmatch
        paths = self.by_basename.get(os.path.basename(pattern), ())
        if pattern.startswith('/'):
            return set(package for path, package in paths if path == pattern)
        return set(package for path, package in paths if fnmatch.fnmatchcase(path, pattern))


def python_origins(modules):
    """{module: file} where Debian's /usr/bin/python3 finds each module with a clean environment (isolated mode, no
    PYTHONPATH, so a devel space or a pyenv cannot stand in for a Debian package); modules it cannot find are left
    out."""
    code = ('import importlib.util, sys\n'
            'for name in sys.argv[1:]:\n'
            '    try:\n'
            '        spec = importlib.util.find_spec(name)\n'
            '    except Exception:\n'
            '        spec = None\n'
            '    if spec is None:\n'
            '        continue\n'
            '    origin = spec.origin if spec.origin not in (None, "built-in", "frozen", "namespace") else None\n'
            '    if origin is None and spec.submodule_search_locations:\n'
            '        origin = list(spec.submodule_search_locations)[0]\n'
            '    if origin:\n'
            '        print(name + "\\t" + origin)\n')
    env = {'PATH': SYSTEM_PATH, 'HOME': '/nonexistent'}
    if not modules:
        return {}
    out = subprocess.run(['/usr/bin/python3', '-I', '-c', code] + sorted(modules), capture_output=True, text=True,
                         env=env, timeout=120).stdout
    return dict(line.split('\t', 1) for line in out.splitlines() if '\t' in line)


def executable_paths(name):
    """Paths dpkg may list for an executable: as found on the system PATH, its merged-/usr twin (/bin vs /usr/bin)
    and, for an alternative or other symlink, the file it resolves to."""
    path = name if name.startswith('/') else shutil.which(name, path=SYSTEM_PATH)
    if not path:
        return []
    paths = [path]
    for a, b in (('/usr/bin/', '/bin/'), ('/usr/sbin/', '/sbin/')):
        if path.startswith(a):
            paths.append(b + path[len(a):])
        elif path.startswith(b):
            paths.append(a + path[len(b):])
    real = os.path.realpath(path)
    if real != path:
        paths.append(real)
    return paths


def locate(needs):
    """{need key: (list of candidate dpkg patterns or absolute paths, human-readable thing searched)}."""
    queries = {}
    origins = python_origins([n.name for n in needs if n.kind == 'python module'])
    for need in needs:
        key = (need.kind, need.name)
        if need.kind == 'python module':
            origin = origins.get(need.name)
            queries[key] = [origin, os.path.realpath(origin)] if origin else []
        elif need.kind == 'cmake package':
            n = need.name
            queries[key] = ['*/%sConfig.cmake' % n, '*/%s-config.cmake' % n.lower(), '*/Find%s.cmake' % n,
                            '*/%s-config.cmake' % n]
        elif need.kind == 'pkg-config module':
            queries[key] = ['*/pkgconfig/%s.pc' % need.name]
        elif need.kind == 'header':
            queries[key] = ['/usr/include/' + need.name, '*/include/*/' + need.name]
        elif need.kind == 'executable':
            queries[key] = executable_paths(need.name)
        elif need.kind == 'ros node':
            package, node = need.name.split('/', 1)
            queries[key] = ['*/lib/%s/%s' % (package, node), '/usr/bin/' + node]
        elif need.kind == 'ros package':
            queries[key] = ['*/share/%s/package.xml' % need.name]
        else:
            queries[key] = []
    return queries


def package_flags(packages):
    """{package: (essential or required, installed)}."""
    flags = {}
    if not packages:
        return flags
    out = subprocess.run(['dpkg-query', '-W', '-f', '${Package}\t${Essential}\t${Priority}\t${db:Status-Abbrev}\n']
                         + sorted(packages), capture_output=True, text=True).stdout
    for line in out.splitlines():
        fields = line.split('\t')
        if len(fields) == 4:
            flags[fields[0]] = (fields[1] == 'yes' or fields[2] == 'required', fields[3].startswith('ii'))
    return flags


def read_list(path):
    packages = set()
    with open(path) as f:
        for line in f:
            line = line.split('#', 1)[0].strip()
            if line:
                packages.add(line)
    return packages


def suggestion(need):
    """A likely providing package for something that is not installed, when Debian's naming convention gives one."""
    if need.kind == 'python module':
        candidates = ['python3-' + need.name.replace('_', '-').lower(), 'python3-' + need.name.lower()]
    elif need.kind in ('cmake package', 'ros package'):
        candidates = ['lib%s-dev' % need.name.replace('_', '-').lower(), 'ros-' + need.name.replace('_', '-')]
    else:
        return None
    for candidate in candidates:
        if subprocess.run(['apt-cache', 'show', candidate], capture_output=True).returncode == 0:
            return candidate
    return None


def audit(repo, list_path, verbose=False):
    """Returns (problems, covered): problem texts, and (need, package) pairs found in the list."""
    listed = read_list(list_path)
    needs = collect(repo)
    queries = locate(needs)
    files = DpkgFiles()
    found = {}
    for pattern in set(p for qs in queries.values() for p in qs if p):
        owners = files.search(pattern)
        if owners:
            found[pattern] = owners
    all_packages = set(p for ps in found.values() for p in ps)
    flags = package_flags(all_packages | TOOLCHAIN)
    problems, covered = [], []
    toolchain_ok = 'build-essential' in listed
    for need in needs:
        key = (need.kind, need.name)
        if need.kind.startswith('unparsable'):
            problems.append('%s (%s)' % (need.label(), need.used_in()))
            continue
        providers = set()
        for pattern in queries[key]:
            if pattern and pattern in found:
                providers |= found[pattern]
                if need.kind in ('header', 'executable', 'ros node'):
                    break  # the first (most specific) match decides
        if not providers:
            hint = suggestion(need)
            problems.append('%s (used in %s) is not provided by any installed Debian package%s' %
                            (need.label(), need.used_in(),
                             '; probably %s, which is not in %s' % (hint, os.path.basename(list_path)) if hint and
                             hint not in listed else ''))
            continue
        exempt = [p for p in providers if flags.get(p, (False, True))[0]]
        in_list = [p for p in providers if p in listed or (p in TOOLCHAIN and toolchain_ok)]
        if exempt or in_list:
            covered.append((need, sorted(in_list or exempt)[0]))
            continue
        problems.append('%s (used in %s) is provided by %s, which is not in %s' %
                        (need.label(), need.used_in(), ' or '.join(sorted(providers)), os.path.basename(list_path)))
    if verbose:
        for need, package in covered:
            print('ok: %s <- %s' % (need.label(), package))
    return problems, covered


def write_junit(path, problems, covered):
    cases = ['  <testcase classname="dependency_audit" name="covered_%d"/>' % len(covered)]
    for problem in problems:
        cases.append('  <testcase classname="dependency_audit" name=%s><failure message=%s>%s</failure></testcase>'
                     % (quoteattr(problem.split(' (')[0]), quoteattr('not in the install list'), escape(problem)))
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, 'w') as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n<testsuite name="dependency_audit" tests="%d" '
                'failures="%d" errors="0">\n%s\n</testsuite>\n' % (len(cases), len(problems), '\n'.join(cases)))


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--repo', default=here, help='repository root (default: this script\'s)')
    parser.add_argument('--list', help='install list (default: REPO/deps/debian-packages.txt)')
    parser.add_argument('--junit', help='also write the result as JUnit XML')
    parser.add_argument('--verbose', action='store_true', help='print every need and the package covering it')
    args = parser.parse_args()
    list_path = args.list or os.path.join(args.repo, 'deps', 'debian-packages.txt')
    if not os.path.isfile(list_path):
        print('audit_deps: no install list at %s' % list_path, file=sys.stderr)
        return 2
    problems, covered = audit(os.path.abspath(args.repo), list_path, args.verbose)
    if args.junit:
        write_junit(args.junit, problems, covered)
    for problem in problems:
        print('audit_deps: MISSING %s' % problem, file=sys.stderr)
    if problems:
        print('audit_deps: %d of %d uses are not covered by %s; add the packages named above' %
              (len(problems), len(problems) + len(covered), list_path), file=sys.stderr)
        return 1
    print('audit_deps: all %d uses (Python modules, CMake packages, headers, executables, ROS packages) are '
          'provided by packages in %s' % (len(covered), os.path.relpath(list_path)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
