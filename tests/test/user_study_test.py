#!/usr/bin/python3
# user_study.launch end to end: user_study_node works through both tasks with the careful user through the real
# planner, learner and proposer nodes, exits, and writes study.csv (a row per task, labels in range) and summary.md.
import csv
import os
import sys
import unittest

import rospy
import rostest

import markers_util as mu


class UserStudyTest(unittest.TestCase):
    def test_the_careful_user_teaches_both_tasks_through_the_nodes(self):
        rospy.init_node('user_study_test')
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


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'user_study_online', UserStudyTest, sys.argv)
