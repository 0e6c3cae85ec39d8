#!/usr/bin/python3
"""rostest: planner_node on a URDF whose collision meshes cannot be loaded stops at start with a message naming the
link and the mesh URI (exit code 1); with ~drop_unloadable_meshes it starts, warns about each dropped mesh and
advertises its services."""
import os
import subprocess
import sys
import unittest

import rospy
import rostest


class PlannerMeshes(unittest.TestCase):
    def setUp(self):
        rospy.init_node('planner_meshes_test', anonymous=True)
        with open(rospy.get_param('~urdf')) as f:
            rospy.set_param('/mesh_check/robot_description', f.read())

    def run_node(self, name, drop):
        env = dict(os.environ, ROS_NAMESPACE='/mesh_check')
        args = ['rosrun', 'coactive_planner', 'planner_node', '__name:=' + name, '_base_link:=base',
                '_tip_link:=right_gripper', '_drop_unloadable_meshes:=' + ('true' if drop else 'false')]
        return subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)

    def test_unloadable_mesh_stops_the_node_naming_link_and_uri(self):
        node = self.run_node('refusing_planner', drop=False)
        output, _ = node.communicate(timeout=120)
        self.assertEqual(node.returncode, 1, output)
        self.assertIn("link '", output)
        self.assertIn('package://baxter_description/meshes/', output)
        self.assertIn('drop_unloadable_meshes', output)

    def test_dropping_is_explicit_and_the_node_then_serves(self):
        node = self.run_node('dropping_planner', drop=True)
        try:
            rospy.wait_for_service('/mesh_check/dropping_planner/sample_trajectories', timeout=120)
        finally:
            node.terminate()
            output, _ = node.communicate(timeout=60)
        self.assertIn("link 'torso'", output)
        self.assertIn("link 'pedestal'", output)
        self.assertIn('drop_unloadable_meshes is set, so that geometry is left out', output)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'planner_meshes', PlannerMeshes, sys.argv)
