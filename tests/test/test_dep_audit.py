#!/usr/bin/python3
"""The dependency audit (scripts/audit_deps.py): it passes on the real install list, fails naming the module and the
package when the list lacks a package the project uses, and judges a small repository of its own correctly."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosunit

REPO = os.path.realpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), '..', '..'))
AUDIT = os.path.join(REPO, 'scripts', 'audit_deps.py')
LIST = os.path.join(REPO, 'deps', 'debian-packages.txt')


def run_audit(repo, list_path):
    return subprocess.run(['/usr/bin/python3', AUDIT, '--repo', repo, '--list', list_path], capture_output=True,
                          text=True, timeout=300)


def packages(path):
    with open(path) as f:
        return [line.split('#', 1)[0].strip() for line in f if line.split('#', 1)[0].strip()]


class DependencyAuditTest(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix='coactive_audit_')

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write_list(self, names):
        path = os.path.join(self.tmp, 'list.txt')
        with open(path, 'w') as f:
            f.write('# test list\n' + '\n'.join(names) + '\n')
        return path

    def test_real_list_covers_the_project(self):
        result = run_audit(REPO, LIST)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn('all', result.stdout)

    def test_list_without_python_geometry_msgs_fails_naming_module_and_package(self):
        names = packages(LIST)
        self.assertIn('python3-geometry-msgs', names)
        result = run_audit(REPO, self.write_list([n for n in names if n != 'python3-geometry-msgs']))
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        culprit = [line for line in result.stderr.splitlines() if 'MISSING python module geometry_msgs ' in line]
        self.assertEqual(len(culprit), 1, result.stderr)
        self.assertIn('python3-geometry-msgs', culprit[0])
        self.assertIn('coactive_msgs', culprit[0])  # imported by the generated coactive_msgs modules

    def test_small_repository(self):
        # A repository of its own: one script importing a Debian-provided module, the standard library and a module
        # of the repository itself, starting one system program; a CMakeLists finding a Debian package.
        repo = os.path.join(self.tmp, 'repo')
        os.makedirs(os.path.join(repo, 'tool'))
        with open(os.path.join(repo, 'tool', 'helper.py'), 'w') as f:
            f.write('VALUE = 1\n')
        with open(os.path.join(repo, 'tool', 'main.py'), 'w') as f:
            f.write('import json\nimport helper\nimport yaml\nimport subprocess\n'
                    "subprocess.run(['ffmpeg', '-version'])\n")
        with open(os.path.join(repo, 'CMakeLists.txt'), 'w') as f:
            f.write('cmake_minimum_required(VERSION 3.10)\nproject(x)\nfind_package(Eigen3 REQUIRED)  # comment\n')
        subprocess.run(['git', 'init', '-q', repo], check=True)
        subprocess.run(['git', '-C', repo, 'add', '.'], check=True)

        complete = run_audit(repo, self.write_list(['python3-yaml', 'ffmpeg', 'libeigen3-dev']))
        self.assertEqual(complete.returncode, 0, complete.stderr)

        lacking = run_audit(repo, self.write_list(['ffmpeg']))
        self.assertEqual(lacking.returncode, 1)
        missing = [line for line in lacking.stderr.splitlines() if 'MISSING' in line]
        self.assertEqual(len(missing), 2, lacking.stderr)
        self.assertTrue(any('python module yaml ' in m and 'python3-yaml' in m and 'tool/main.py:3' in m
                            for m in missing), missing)
        self.assertTrue(any('cmake package Eigen3 ' in m and 'libeigen3-dev' in m for m in missing), missing)
        self.assertNotIn('json', lacking.stderr)    # standard library
        self.assertNotIn('helper', lacking.stderr)  # the repository's own module

    def test_module_that_no_package_provides_fails(self):
        repo = os.path.join(self.tmp, 'repo')
        os.makedirs(repo)
        with open(os.path.join(repo, 'main.py'), 'w') as f:
            f.write('import coactive_surely_not_a_module\n')
        subprocess.run(['git', 'init', '-q', repo], check=True)
        subprocess.run(['git', '-C', repo, 'add', '.'], check=True)
        result = run_audit(repo, self.write_list(['ffmpeg']))
        self.assertEqual(result.returncode, 1)
        self.assertIn('coactive_surely_not_a_module', result.stderr)
        self.assertIn('not provided by any installed Debian package', result.stderr)


if __name__ == '__main__':
    rosunit.unitrun('coactive_tests', 'dependency_audit', DependencyAuditTest, sysargs=sys.argv)
