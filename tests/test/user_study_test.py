#!/usr/bin/python3
# user_study.launch end to end: user_study_node works through both tasks with the careful user through the real
# planner, learner and proposer nodes, exits, and writes study.csv (a row per task, labels in range) and summary.md;
# a user_study_node given an unknown user protocol exits at once with the parameter named.
import csv
import os
import subprocess
import sys
import unittest

import rospy
import rostest

import markers_util as mu


class UserStudyTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('user_study_test')

    def test_the_careful_user_teaches_both_tasks_through_the_nodes(self):
        results = rospy.get_param('~results_dir')
        summary = os.path.join(results, 'summary.md')
        mu.wait_for_outputs(self, summary, '/user_study', 270.0)
        with open(os.path.join(results, 'study.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(sorted(r['task'] for r in rows),
                         ['grocery/g03_knife_checkout_a', 'grocery/g07_coffee_checkout_b'])
        feedbacks = proposals = 0
        for r in rows:
            self.assertEqual(r['profile'], 'careful')
            self.assertEqual(r['failed'], '0', 'the interface refused a feedback: %s' % r)
            first, last, best = int(r['first_label']), int(r['last_label']), int(r['best_label'])
            self.assertTrue(1 <= first <= 5 and 1 <= last <= best <= 5, r)
            if r['satisfied'] == '1':  # at s* >= -0.10 as perceived (judgement noise 0.05): label 5, or a 4 near it
                self.assertGreaterEqual(last, 4, 'careful is satisfied near label 5 only: %s' % r)
            feedbacks += int(r['rerank']) + int(r['corrections'])
            proposals += int(r['proposals'])
        knife = [r for r in rows if r['task'].endswith('g03_knife_checkout_a')][0]
        # g03's sampled set holds many label-5 carries (results/eval/report.md): the user gets one on top.
        self.assertEqual(knife['satisfied'], '1', knife)
        if feedbacks:
            self.assertGreater(proposals, 0, 'nothing was proposed for the learned preferences')
        text = open(summary).read()
        self.assertIn('| careful | 2 |', text)
        self.assertIn('user protocol paper', text)
        mu.remove_learner_store()
        mu.remove_temporary(results)

    def test_an_unknown_user_protocol_is_refused_by_name(self):
        # Bad settings end the node before it waits for any service, with the parameter named.
        task = os.path.join(rospy.get_param('~tasks_dir'), 'grocery', 'g03_knife_checkout_a.yaml')
        run = subprocess.run(['rosrun', 'coactive_demo', 'user_study_node', '__name:=user_study_bad_protocol',
                              '_task_files:=' + task, '_results_dir:=/tmp/coactive_user_study_bad_protocol',
                              '_protocol:=bogus'], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
        self.assertEqual(run.returncode, 1, run.stdout)
        text = run.stdout.decode(errors='replace')
        self.assertIn('user_study_bad_protocol/protocol', text)
        self.assertIn("'bogus' is not paper or jnd", text)
        self.assertFalse(os.path.exists('/tmp/coactive_user_study_bad_protocol/summary.md'))


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'user_study_online', UserStudyTest, sys.argv)
