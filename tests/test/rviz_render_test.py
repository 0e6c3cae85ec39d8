#!/usr/bin/python3
# Real Rviz renders the recording config offscreen (Xvfb, Mesa software GL): the screenshot holds the red, green and
# blue paths of the marker server's top three trajectories (counted pixels).
import os
import subprocess
import sys
import unittest

import rospkg
import rospy
import rostest
from coactive_msgs.msg import DisplayState

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path('coactive_demo'), 'scripts'))
import coactive_record  # noqa: E402

import markers_util as mu  # noqa: E402

MIN_PIXELS = 100


class RvizRenderTest(unittest.TestCase):
    def setUp(self):
        self.xvfb = None
        self.rviz = None

    def tearDown(self):
        coactive_record.stop(self.rviz)
        if self.xvfb:
            self.xvfb.stop()

    def test_three_path_colours_on_screen(self):
        rospy.init_node('rviz_render_test')
        config = rospy.get_param('~rviz_config')
        frame = rospy.get_param('~fixed_frame')
        path = rospy.get_param('~screenshot')
        display = mu.Latest('/coactive_markers/display_state', DisplayState)
        shown = display.wait(lambda d: len(d.top) == 3, 300.0, 'three shown paths')
        self.assertEqual(shown.scene.header.frame_id, frame)

        self.xvfb = coactive_record.Xvfb(1280, 720)
        self.rviz = coactive_record.start_rviz(self.xvfb, config, frame, path + '.rviz.log')
        counts = coactive_record.wait_for_paths(self.xvfb, path, MIN_PIXELS, 180.0)
        self.assertIsNone(self.rviz.poll(), 'rviz exited; see ' + path + '.rviz.log')
        for colour in ('red', 'green', 'blue'):
            self.assertGreaterEqual(counts[colour], MIN_PIXELS,
                                    '%s path: %d pixels in %s (all: %s)' % (colour, counts[colour], path, counts))
        mu.remove_learner_store()


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'rviz_render', RvizRenderTest, sys.argv)
