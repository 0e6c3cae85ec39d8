#!/usr/bin/python3
# demo.launch headless: the demo user node works through every task and exits 0, having written summary.md (one row
# per task) and progress.csv (a row per decision, labels and nDCG in range).
import csv
import os
import sys
import unittest

import rospy
import rostest

import markers_util as mu


class DemoHeadlessTest(unittest.TestCase):
    def test_demo_finishes_and_writes_outputs(self):
        rospy.init_node('demo_headless_test')
        results = rospy.get_param('~results_dir')
        tasks = rospy.get_param('~tasks')
        summary = os.path.join(results, 'summary.md')
        mu.wait_for_outputs(self, summary, '/demo_user', 540.0)
        text = open(summary).read()
        self.assertEqual(text.count('| grocery/'), tasks, text)
        with open(os.path.join(results, 'progress.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertGreaterEqual(len(rows), tasks)
        self.assertEqual(len(set(r['task'] for r in rows)), tasks)
        ends = [r for r in rows if r['action'] in ('satisfied', 'give_up')]
        self.assertEqual(len(ends), tasks, 'every task ends satisfied or given up')
        for r in rows:
            self.assertIn(int(r['top_label']), range(1, 6))
            self.assertTrue(0.0 <= float(r['ndcg_at_1']) <= 1.0 and 0.0 <= float(r['ndcg_at_3']) <= 1.0)
        mu.remove_learner_store()
        mu.remove_temporary(results)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'demo_headless', DemoHeadlessTest, sys.argv)
