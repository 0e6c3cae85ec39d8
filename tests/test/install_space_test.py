#!/usr/bin/python3
"""rostest: the workspace installs (cmake_install.cmake of the build directory into its install prefix) and the
install space runs the demo: `roslaunch coactive_bringup demo.launch` in an environment that sources only
install/setup.bash, on its own master, finds every package, node, launch file, robot and task file there, and the
simulated person finishes the tasks."""
import os
import re
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest

PORT = 11467


class InstallSpace(unittest.TestCase):
    def test_install_space_runs_the_demo(self):
        rospy.init_node('install_space_test', anonymous=True)
        build = rospy.get_param('~build_dir')
        cache = open(os.path.join(build, 'CMakeCache.txt')).read()
        prefix = re.search(r'^CMAKE_INSTALL_PREFIX:PATH=(.*)$', cache, re.M).group(1)
        installed = subprocess.run(['cmake', '-P', os.path.join(build, 'cmake_install.cmake')], cwd=build,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
        self.assertEqual(installed.returncode, 0, installed.stdout[-3000:])
        setup = os.path.join(prefix, 'setup.bash')
        self.assertTrue(os.path.exists(setup), setup)

        home = tempfile.mkdtemp(prefix='coactive_install_home_')
        script = ('source "%s" && echo "packages: $ROS_PACKAGE_PATH" && echo "bringup: $(rospack find coactive_bringup)" '
                  '&& echo "planner: $(rospack find coactive_planner)" && '
                  'exec roslaunch -p %d coactive_bringup demo.launch store_dir:=%s/store num_candidates:=30 '
                  'max_feedbacks:=3' % (setup, PORT, home))
        env = {'HOME': home, 'ROS_HOME': home, 'PATH': '/usr/bin:/bin:/usr/sbin:/sbin',
               'ROS_MASTER_URI': 'http://127.0.0.1:%d' % PORT, 'ROS_IP': '127.0.0.1'}
        run = subprocess.run(['bash', '-c', script], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             text=True, timeout=480)
        out = run.stdout
        share = os.path.join(prefix, 'share')
        self.assertIn('packages: ' + share, out)
        self.assertIn('bringup: ' + os.path.join(share, 'coactive_bringup'), out)
        self.assertIn('planner: ' + os.path.join(share, 'coactive_planner'), out)
        self.assertIn(os.path.join(share, 'coactive_bringup', 'launch', 'demo.launch'), out)
        self.assertEqual(len(re.findall(r'^task \d/4 ', out, re.M)), 4, out[-4000:])
        self.assertIn('satisfied after', out, out[-4000:])
        self.assertNotIn('[FATAL]', out, out[-4000:])


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'install_space', InstallSpace, sys.argv)
