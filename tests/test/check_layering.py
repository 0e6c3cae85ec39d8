#!/usr/bin/python3
"""The package layers of the stack (README, "What is here"): each package's manifest and CMakeLists name only the
packages below it, and the built nodes link only what their layer allows (ldd) — the learner never links OMPL, the
marker server never links the planner, the learner or the simulation — and every log line of the C++ sources goes
to a named logger of the one scheme coactive.<package>.<component> (so `rosconsole set` reaches a component).

Usage: check_layering.py --repo DIR --devel DIR -o RESULT.xml   (JUnit, one test case per check)
"""
import argparse
import os
import re
import subprocess
import sys
from xml.sax.saxutils import escape, quoteattr

# Which coactive packages each package may depend on (build, exec or test), from the ground floor up.
ALLOWED = {
    'coactive_core': set(),
    'coactive_msgs': set(),
    'coactive_ros': {'coactive_core', 'coactive_msgs'},
    'coactive_planner': {'coactive_core', 'coactive_msgs', 'coactive_ros'},
    'coactive_learner': {'coactive_core', 'coactive_msgs', 'coactive_ros'},
    'coactive_markers': {'coactive_core', 'coactive_msgs', 'coactive_ros'},
    'coactive_executor': {'coactive_core', 'coactive_msgs', 'coactive_ros', 'coactive_planner'},
    'coactive_sim': {'coactive_core', 'coactive_msgs', 'coactive_ros', 'coactive_planner', 'coactive_learner'},
    'coactive_proposer': {'coactive_core', 'coactive_msgs', 'coactive_ros', 'coactive_planner', 'coactive_learner'},
    'coactive_demo': {'coactive_core', 'coactive_msgs', 'coactive_ros', 'coactive_planner', 'coactive_learner',
                      'coactive_markers', 'coactive_sim'},
    'coactive_bringup': {'coactive_core', 'coactive_msgs', 'coactive_ros', 'coactive_planner', 'coactive_learner',
                         'coactive_markers', 'coactive_sim', 'coactive_demo', 'coactive_executor',
                         'coactive_proposer'},
}
# Shared libraries a node must not load (ldd, transitively): (node, forbidden library name patterns).
FORBIDDEN_LINKS = [
    ('coactive_learner/learner_node', [r'libompl', r'libcoactive_planner', r'libcoactive_sim', r'liburdfdom']),
    ('coactive_markers/marker_server_node', [r'libompl', r'libcoactive_planner', r'libcoactive_learner',
                                             r'libcoactive_sim', r'libcoactive_demo', r'libdlib']),
    ('coactive_planner/planner_node', [r'libcoactive_learner', r'libcoactive_sim', r'libcoactive_markers',
                                       r'libdlib']),
]


def manifest_dependencies(path):
    with open(path) as f:
        text = f.read()
    text = re.sub(r'<!--.*?-->', '', text, flags=re.DOTALL)
    return set(re.findall(r'<(?:\w+_)?depend>\s*(coactive_\w+)\s*</(?:\w+_)?depend>', text))


def cmake_dependencies(path):
    with open(path) as f:
        text = re.sub(r'#[^\n]*', '', f.read())
    found = set()
    for match in re.finditer(r'find_package\s*\(([^)]*)\)', text):
        found |= set(re.findall(r'\b(coactive_\w+)\b', match.group(1)))
    return found


def check_packages(repo):
    cases = []
    for package, allowed in sorted(ALLOWED.items()):
        directory = os.path.join(repo, 'src', package)
        if not os.path.isdir(directory):
            cases.append((package, 'package directory %s is missing' % directory))
            continue
        used = manifest_dependencies(os.path.join(directory, 'package.xml'))
        used |= cmake_dependencies(os.path.join(directory, 'CMakeLists.txt'))
        used.discard(package)
        extra = sorted(used - allowed)
        cases.append((package, '%s depends on %s, above its layer (allowed: %s)' %
                      (package, ', '.join(extra), ', '.join(sorted(allowed)) or 'no coactive package')
                      if extra else None))
    return cases


def check_links(devel):
    cases = []
    for node, patterns in FORBIDDEN_LINKS:
        path = os.path.join(devel, 'lib', node)
        name = 'links_' + node.replace('/', '_')
        if not os.path.isfile(path):
            cases.append((name, 'node %s was not built' % path))
            continue
        out = subprocess.run(['ldd', path], capture_output=True, text=True).stdout
        libraries = [line.split()[0] for line in out.splitlines() if line.strip()]
        bad = sorted(set(lib for lib in libraries for p in patterns if re.search(p, lib)))
        cases.append((name, '%s loads %s' % (node, ', '.join(bad)) if bad else None))
    return cases


LOG_MACRO = re.compile(r'\bROS_(?:DEBUG|INFO|WARN|ERROR|FATAL)\w*\(\s*([^,)]*)')
LOGGER_CONSTANT = re.compile(r'kLogger\[\]\s*=\s*"([^"]*)"')


def check_loggers(repo):
    """Every ROS_* log macro under src/ is a _NAMED one whose name is kLogger or a literal; every kLogger and literal
    is coactive.<package without coactive_>.<component>."""
    cases = []
    for package in sorted(ALLOWED):
        short = package[len('coactive_'):]
        scheme = re.compile(r'^coactive\.%s\.[a-z_]+$' % short)
        bad = []
        for root, _, files in os.walk(os.path.join(repo, 'src', package)):
            for name in sorted(files):
                if not name.endswith(('.cpp', '.h')):
                    continue
                path = os.path.join(root, name)
                text = open(path, encoding='utf-8').read()
                where = os.path.relpath(path, repo)
                for match in LOG_MACRO.finditer(text):
                    macro = match.group(0)
                    if '_NAMED' not in macro:
                        bad.append('%s: %s is not a named logger' % (where, macro.split('(')[0]))
                        continue
                    argument = match.group(1).strip()
                    if argument == 'kLogger':
                        continue
                    if not scheme.match(argument.strip('"')):
                        bad.append('%s: logger %s' % (where, argument))
                for constant in LOGGER_CONSTANT.findall(text):
                    if not scheme.match(constant):
                        bad.append('%s: kLogger "%s"' % (where, constant))
        cases.append(('loggers_' + package, '; '.join(bad) + ' (scheme: coactive.%s.<component>)' % short
                      if bad else None))
    return cases


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--repo', required=True)
    parser.add_argument('--devel', required=True)
    parser.add_argument('-o', '--output', required=True)
    args = parser.parse_args()
    cases = check_packages(args.repo) + check_links(args.devel) + check_loggers(args.repo)
    failures = [(n, e) for n, e in cases if e]
    lines = []
    for name, error in cases:
        if error:
            print('FAILURE %s: %s' % (name, error), file=sys.stderr)
            lines.append('  <testcase classname="layering" name=%s><failure message=%s>%s</failure></testcase>' %
                         (quoteattr(name), quoteattr('layer violated'), escape(error)))
        else:
            print('passed: ' + name)
            lines.append('  <testcase classname="layering" name=%s/>' % quoteattr(name))
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    with open(args.output, 'w') as f:
        f.write('<?xml version="1.0" encoding="utf-8"?>\n<testsuite name="layering" tests="%d" failures="%d" '
                'errors="0">\n%s\n</testsuite>\n' % (len(cases), len(failures), '\n'.join(lines)))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
