#!/usr/bin/python3
"""The roslaunch check (roslaunch.rlutil.check_roslaunch: XML, args, includes, packages, node executables) of launch
files that live outside a package, reached by their real path (roslaunch-check needs the file inside a package, and
these files include each other through $(dirname)). Writes one JUnit test case per file.
Usage: check_launch_files.py -o RESULT.xml FILE.launch..."""
import argparse
import os
import sys
from xml.sax.saxutils import escape, quoteattr

import roslaunch.rlutil


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('-o', '--output', required=True)
    parser.add_argument('files', nargs='+')
    args = parser.parse_args()
    cases, failures = [], 0
    for path in args.files:
        real = os.path.realpath(path)
        error = roslaunch.rlutil.check_roslaunch(real) if os.path.isfile(real) else 'no such file: ' + real
        name = os.path.basename(real)
        if error:
            failures += 1
            print('FAILURE %s:\n%s' % (real, error), file=sys.stderr)
            cases.append('  <testcase classname="launch_check" name=%s><failure message=%s>%s</failure></testcase>' %
                         (quoteattr(name), quoteattr('roslaunch check failed'), escape(error)))
        else:
            print('passed: ' + real)
            cases.append('  <testcase classname="launch_check" name=%s/>' % quoteattr(name))
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    with open(args.output, 'w') as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n<testsuite name="launch_check" tests="%d" failures="%d" '
                'errors="0">\n%s\n</testsuite>\n' % (len(cases), failures, '\n'.join(cases)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
