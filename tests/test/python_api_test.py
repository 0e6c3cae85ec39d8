#!/usr/bin/python3
"""rostest: coactive.load_task reads every task file of the repository into a Scene the planner accepts, refuses a
malformed one naming the file and the key; the README's example (coactive_example.py) runs to the end against the
nodes and its feedback is learned; a service error reaches Python as a CoactiveError with the status name."""
import glob
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
import yaml
from coactive_msgs.msg import Scene

import coactive


class PythonApi(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('python_api_test', anonymous=True)
        cls.tasks = sorted(glob.glob(os.path.join(rospy.get_param('~tasks_dir'), '*', '*.yaml')))

    def test_every_task_file_loads_as_a_scene(self):
        self.assertGreater(len(self.tasks), 40)
        for path in self.tasks:
            scene = coactive.load_task(path)
            with open(path) as f:
                raw = yaml.safe_load(f)
            self.assertIsInstance(scene, Scene)
            self.assertEqual(scene.id, raw['id'])
            self.assertEqual(len(scene.objects), len(raw.get('objects') or []))
            self.assertEqual(len(scene.start_positions), len(scene.joint_names))

    def test_a_malformed_task_names_the_file_and_key(self):
        with open(self.tasks[0]) as f:
            raw = yaml.safe_load(f)
        raw['objects'][0]['colour'] = 'red'
        bad = os.path.join(tempfile.mkdtemp(), 'bad_task.yaml')
        with open(bad, 'w') as f:
            yaml.safe_dump(raw, f)
        with self.assertRaises(coactive.TaskError) as error:
            coactive.load_task(bad)
        self.assertIn('bad_task.yaml', str(error.exception))
        self.assertIn('objects[0].colour', str(error.exception))

    def test_the_readme_example_runs_and_teaches(self):
        task = [t for t in self.tasks if t.endswith('g04_cup_checkout_a.yaml')][0]
        run = subprocess.run(['rosrun', 'coactive_bringup', 'coactive_example.py', task, 'readme_user'],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
        self.assertEqual(run.returncode, 0, run.stdout)
        self.assertIn('sampled 20 candidates for grocery/g04_cup_checkout_a', run.stdout)
        self.assertIn('feedback learned (weights version 1)', run.stdout)
        self.assertIn('corrected waypoint', run.stdout)
        self.assertEqual(coactive.Learner().weights('readme_user').version, 1)

    def test_service_errors_become_coactive_errors(self):
        scene = coactive.load_task(self.tasks[0])
        scene.header.frame_id = 'no_such_frame'
        with self.assertRaises(coactive.CoactiveError) as error:
            coactive.Planner().sample(scene, count=3)
        self.assertIn('sample_trajectories', str(error.exception))
        self.assertNotEqual(error.exception.code, 0)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'python_api', PythonApi, sys.argv)
