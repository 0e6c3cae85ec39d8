#!/usr/bin/python3
"""rostest: a 6-DoF arm no other test uses, whose collision geometry is STL meshes written by this test, brought up
with `roslaunch coactive_bringup robot.launch urdf:=... config:=... task:=...`: planner_node samples 30 valid
trajectories for it and the learner ranks them; a start configuration that puts the forearm mesh into the crate is
refused as colliding, naming the forearm link and the crate; the same arm with that mesh missing and
drop_unloadable_meshes set accepts it (it no longer sees the forearm)."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest

import coactive
import own_robot

COLLIDING_START = [-0.785398, 0.2, -0.3, 0.0, 0.0, 0.0]  # the forearm runs through the crate


class OwnRobot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('own_robot_test', anonymous=True)
        cls.dir = tempfile.mkdtemp(prefix='coactive_own_robot_')
        cls.paths = own_robot.write_robot(cls.dir)
        cls.launch = subprocess.Popen(
            ['roslaunch', 'coactive_bringup', 'robot.launch', 'urdf:=' + cls.paths['urdf'], 'base_link:=base_link',
             'tip_link:=tool0', 'config:=' + cls.paths['config'], 'task:=' + cls.paths['task'], 'rviz:=false',
             'num_candidates:=20', 'store_dir:=' + os.path.join(cls.dir, 'store')],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        cls.scene = coactive.load_task(cls.paths['task'])
        cls.planner = coactive.Planner(timeout=120.0)
        cls.learner = coactive.Learner(timeout=120.0)

    @classmethod
    def tearDownClass(cls):
        cls.launch.terminate()
        cls.launch.communicate(timeout=60)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_samples_thirty_valid_trajectories_and_ranks_them(self):
        trajectories = self.planner.sample(self.scene, count=30, seed=1, time_budget=30.0)
        self.assertEqual(len(trajectories), 30)
        for t in trajectories:
            self.assertEqual(t.scene_id, self.scene.id)
            self.assertEqual(list(t.joint_trajectory.joint_names), own_robot.JOINT_NAMES)
            self.assertEqual(len(t.wrist_positions), len(t.joint_trajectory.points))
        ranked = self.learner.rank('own_user', self.scene, trajectories)
        self.assertEqual(sorted(ranked.order), list(range(30)))

    def test_a_mesh_link_in_an_obstacle_collides_and_is_unseen_once_dropped(self):
        colliding = coactive.load_task(self.paths['task'])
        colliding.start_positions = COLLIDING_START
        with self.assertRaises(coactive.CoactiveError) as refused:
            self.planner.sample(colliding, count=5, seed=2, time_budget=10.0)
        self.assertIn('START_IN_COLLISION', str(refused.exception))
        self.assertIn('forearm_link', str(refused.exception))
        self.assertIn('crate', str(refused.exception))

        with open(self.paths['urdf_missing']) as f:
            rospy.set_param('/dropped/robot_description', f.read())
        node = subprocess.Popen(['rosrun', 'coactive_planner', 'planner_node', '_base_link:=base_link',
                                 '_tip_link:=tool0', '_drop_unloadable_meshes:=true'],
                                env=dict(os.environ, ROS_NAMESPACE='/dropped'), stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        try:
            dropped = coactive.Planner('/dropped/coactive_planner', timeout=120.0)
            found = dropped.sample(colliding, count=5, seed=2, time_budget=20.0, allow_partial=True)
            self.assertGreater(len(found), 0, 'without its forearm mesh the arm plans through the crate')
        finally:
            node.terminate()
            output, _ = node.communicate(timeout=60)
        self.assertIn("link 'forearm_link'", output)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'own_robot', OwnRobot, sys.argv)
