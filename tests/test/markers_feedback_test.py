#!/usr/bin/python3
# The marker server on raw InteractiveMarkerFeedback, as Rviz publishes it: MENU_SELECT "prefer" on the rank-3 path,
# a waypoint drag (MOUSE_DOWN, POSE_UPDATE, MOUSE_UP) and its live preview, "submit correction", malformed feedback
# that must be ignored with a logged reason and change nothing, a flood of it that must not cost a real click, and
# "next task" past a broken task file.
import copy
import math
import sys
import unittest

import rospy
import rostest
from coactive_msgs.msg import DisplayState
from coactive_msgs.srv import CompleteTrajectory, CompleteTrajectoryRequest
from rosgraph_msgs.msg import Log
from visualization_msgs.msg import InteractiveMarkerFeedback as F
from visualization_msgs.msg import InteractiveMarkerInit

import markers_util as mu

STEP_TIMEOUT = 120.0


class MarkerFeedbackTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('markers_feedback_test')
        cls.profile = rospy.get_param('~profile')
        cls.display = mu.Latest('/coactive_markers/display_state', DisplayState)
        cls.markers = mu.Latest('/coactive_markers/update_full', InteractiveMarkerInit)
        cls.rosout = mu.RosoutWatcher('/coactive_markers')
        cls.pub = rospy.Publisher('/coactive_markers/feedback', F, queue_size=100)
        cls.display.wait(lambda d: len(d.top) == 3, 300.0, 'the first task with three shown paths')
        mu.wait_for_subscribers(cls.pub)

    def send(self, *feedbacks):
        for f in feedbacks:
            self.pub.publish(f)

    def wait_handled(self, before, count=1):
        return self.display.wait(lambda d: d.feedback_messages >= before.feedback_messages + count, STEP_TIMEOUT,
                                 '%d more feedback message(s) handled' % count)

    def shown_markers(self):
        init = self.markers.get()
        return set(m.name for m in init.markers) if init else set()

    def test_1_prefer_rank_three_learns_and_moves_it_up(self):
        # One TPP step guarantees s'(better) > s'(shown): the clicked path moves up past the old top, which loses
        # the top place. Its absolute rank may still fall if other candidates align better with the update.
        before = self.display.get()
        frame = before.scene.header.frame_id
        clicked = before.top[2].id
        old_top = before.top[0].id
        version = mu.latest_weight_version(self.profile)
        self.send(mu.feedback('path_rank_3', F.MENU_SELECT, frame, menu_entry=mu.PREFER))
        after = self.wait_handled(before)
        self.assertEqual(after.last_status.code, 0, after.last_status.message)
        self.assertEqual(mu.latest_weight_version(self.profile), version + 1)
        self.assertEqual(after.weight_version, version + 1)
        self.assertEqual(after.feedback_count, before.feedback_count + 1)
        ranks = [t.id for t in after.ranked]
        self.assertIn(clicked, ranks)
        self.assertLess(ranks.index(clicked), ranks.index(old_top), 'the preferred path must pass the old top')
        self.assertGreater(after.ranked_scores[ranks.index(clicked)], after.ranked_scores[ranks.index(old_top)])
        self.assertNotEqual(after.top[0].id, old_top)
        rospy.loginfo('preferred %s: rank 3 -> %d; old top %s: rank 1 -> %d', clicked, ranks.index(clicked) + 1,
                      old_top, ranks.index(old_top) + 1)

    def test_1a_show_other_paths_pages_down_and_a_click_there_is_feedback_on_that_rank(self):
        before = self.display.get()
        frame = before.scene.header.frame_id
        self.assertEqual(list(before.shown_ranks), [1, 2, 3])
        self.assertTrue(before.other_paths)
        self.send(mu.feedback('path_rank_1', F.MENU_SELECT, frame, menu_entry=mu.SHOW_OTHERS))
        paged = self.wait_handled(before)
        self.assertEqual(paged.last_status.code, 0, paged.last_status.message)
        self.assertEqual(list(paged.shown_ranks), [1, 4, 5])
        self.assertEqual([t.id for t in paged.top], [paged.ranked[r - 1].id for r in (1, 4, 5)])
        self.assertEqual(paged.feedback_count, before.feedback_count, 'showing other paths is not feedback')
        self.assertEqual(paged.weight_version, before.weight_version)
        clicked = paged.top[1].id  # rank 4, on path_rank_2
        version = mu.latest_weight_version(self.profile)
        self.send(mu.feedback('path_rank_2', F.MENU_SELECT, frame, menu_entry=mu.PREFER))
        after = self.wait_handled(paged)
        self.assertEqual(after.last_status.code, 0, after.last_status.message)
        self.assertEqual(mu.latest_weight_version(self.profile), version + 1)
        ranks = [t.id for t in after.ranked]
        self.assertLess(ranks.index(clicked), ranks.index(paged.top[0].id), 'the rank-4 path must pass the old top')
        self.assertEqual(list(after.shown_ranks), [1, 2, 3], 'a new ranking shows ranks 1-3 again')

    def test_2_drag_shows_a_corrected_valid_trajectory_and_submit_learns(self):
        before = self.display.get()
        frame = before.scene.header.frame_id
        self.assertTrue(before.waypoint_markers, 'no waypoint markers shown')
        name = before.waypoint_markers[len(before.waypoint_markers) // 2]
        index = before.waypoint_indices[len(before.waypoint_markers) // 2]
        start = before.top[0].object_poses[index]
        target = copy.deepcopy(start)
        target.position.z += 0.05
        steps = []
        for k in range(1, 4):
            p = copy.deepcopy(start)
            p.position.z += 0.05 * k / 3.0
            steps.append(mu.feedback(name, F.POSE_UPDATE, frame, pose=p, control='move_z'))
        self.send(mu.feedback(name, F.MOUSE_DOWN, frame, pose=start, control='move_z'), *steps)
        self.send(mu.feedback(name, F.MOUSE_UP, frame, pose=target, control='move_z'))
        shown = self.wait_handled(before, 5)
        self.assertEqual(shown.last_status.code, 0, shown.last_status.message)
        self.assertTrue(shown.correction_pending)
        self.assertEqual(list(shown.corrected_waypoints), [index])
        corrected = shown.corrected
        self.assertEqual(len(corrected.object_poses), len(before.top[0].object_poses))
        self.assertLess(mu.distance(corrected.object_poses[index].position, target.position), 0.01)
        rospy.wait_for_service('/coactive_planner/complete_trajectory', 30.0)
        complete = rospy.ServiceProxy('/coactive_planner/complete_trajectory', CompleteTrajectory)
        check = complete(CompleteTrajectoryRequest(scene=shown.scene, path=corrected.joint_trajectory, num_waypoints=0))
        self.assertEqual(check.status.code, 0, 'the shown correction is not valid: ' + check.status.message)
        self.markers.wait(lambda m: 'corrected_path' in set(x.name for x in m.markers), STEP_TIMEOUT,
                          'the corrected_path marker on update_full')

        version = mu.latest_weight_version(self.profile)
        self.send(mu.feedback('corrected_path', F.MENU_SELECT, frame, menu_entry=mu.SUBMIT))
        after = self.wait_handled(shown)
        self.assertEqual(after.last_status.code, 0, after.last_status.message)
        self.assertEqual(mu.latest_weight_version(self.profile), version + 1)
        self.assertEqual(after.feedback_count, shown.feedback_count + 1)
        self.assertFalse(after.correction_pending)
        self.assertEqual(after.num_candidates, shown.num_candidates + 1)
        self.assertIn(corrected.id, [t.id for t in after.ranked])

    def test_2a_dragging_shows_the_deformation_live_and_the_release_keeps_it(self):
        before = self.display.get()
        frame = before.scene.header.frame_id
        name = before.waypoint_markers[0]
        index = before.waypoint_indices[0]
        start = before.top[0].object_poses[index]
        dragged = copy.deepcopy(start)
        dragged.position.z += 0.04
        self.send(mu.feedback(name, F.MOUSE_DOWN, frame, pose=start, control='move_z'),
                  mu.feedback(name, F.POSE_UPDATE, frame, pose=dragged, control='move_z'))
        live = self.display.wait(lambda d: d.preview_shown, STEP_TIMEOUT, 'the live preview of the drag')
        self.assertFalse(live.correction_pending)
        preview = live.preview
        self.assertLess(mu.distance(preview.object_poses[index].position, dragged.position), 0.01)
        moved = [k for k in range(len(preview.object_poses))
                 if mu.distance(preview.object_poses[k].position, before.top[0].object_poses[k].position) > 1e-4]
        self.assertGreater(len(moved), 3, 'the whole motion follows the drag, not one waypoint')
        self.markers.wait(lambda m: 'preview_path' in set(x.name for x in m.markers), STEP_TIMEOUT,
                          'the preview_path marker on update_full')
        self.send(mu.feedback(name, F.MOUSE_UP, frame, pose=dragged, control='move_z'))
        released = self.display.wait(lambda d: d.correction_pending and not d.preview_shown, STEP_TIMEOUT,
                                     'the drag became the pending correction')
        self.assertEqual(list(released.corrected_waypoints), [index])
        self.send(mu.feedback('corrected_path', F.MENU_SELECT, frame, menu_entry=mu.DISCARD))
        self.display.wait(lambda d: not d.correction_pending, STEP_TIMEOUT, 'the correction discarded')

    def test_3_malformed_feedback_is_ignored_with_a_reason_and_changes_nothing(self):
        before = self.display.get()
        frame = before.scene.header.frame_id
        version = mu.latest_weight_version(self.profile)
        nan_pose = copy.deepcopy(before.top[0].object_poses[before.waypoint_indices[0]])
        nan_pose.position.x = float('nan')
        zero_quaternion = copy.deepcopy(nan_pose)
        zero_quaternion.position.x = 0.5
        zero_quaternion.orientation.x = zero_quaternion.orientation.y = 0.0
        zero_quaternion.orientation.z = zero_quaternion.orientation.w = 0.0
        bad = [
            (mu.feedback('no_such_marker', F.MENU_SELECT, frame, menu_entry=mu.PREFER), 'unknown marker name'),
            (mu.feedback('path_rank_2', F.MENU_SELECT, frame, menu_entry=99), 'menu_entry_id 99'),
            (mu.feedback('path_rank_1', F.MENU_SELECT, frame, menu_entry=mu.PREFER), 'menu_entry_id 1'),
            (mu.feedback(before.waypoint_markers[0], F.MOUSE_UP, frame, pose=nan_pose), 'non-finite'),
            (mu.feedback(before.waypoint_markers[0], F.POSE_UPDATE, frame, pose=zero_quaternion), 'zero quaternion'),
            (mu.feedback(before.waypoint_markers[0], F.MOUSE_UP, 'odom_combined'), "'odom_combined'"),
            (mu.feedback('path_rank_2', F.BUTTON_CLICK, frame), 'BUTTON'),
            (mu.feedback('path_rank_2', F.POSE_UPDATE, frame), 'no move or rotate control'),
            (mu.feedback('path_rank_2', 42, frame), 'event_type 42'),
        ]
        self.send(*[f for f, _ in bad])
        after = self.display.wait(lambda d: d.rejected_messages >= before.rejected_messages + len(bad), STEP_TIMEOUT,
                                  'every malformed message rejected')
        self.assertEqual(after.rejected_messages, before.rejected_messages + len(bad))
        for _, reason in bad:
            self.assertTrue(self.rosout.wait_for(reason, Log.WARN, 10.0), 'no warning naming "%s"' % reason)
        self.assertEqual(after.revision, before.revision)
        self.assertEqual([t.id for t in after.ranked], [t.id for t in before.ranked])
        self.assertEqual(after.weight_version, before.weight_version)
        self.assertEqual(after.feedback_count, before.feedback_count)
        self.assertEqual(after.correction_pending, before.correction_pending)
        self.assertEqual(mu.latest_weight_version(self.profile), version)
        # The NaN pose the server recorded for the waypoint marker must not have reached Rviz.
        init = self.markers.get()
        for marker in init.markers:
            self.assertFalse(math.isnan(marker.pose.position.x), marker.name)

    def test_3b_a_flood_of_malformed_feedback_does_not_cost_a_real_click(self):
        before = self.display.get()
        frame = before.scene.header.frame_id
        version = mu.latest_weight_version(self.profile)
        flood = rospy.Publisher('/coactive_markers/feedback', F, queue_size=5000)
        mu.wait_for_subscribers(flood)
        junk = mu.feedback('no_such_marker', F.MENU_SELECT, frame, menu_entry=mu.PREFER)
        for i in range(3000):
            if i == 1500:
                flood.publish(mu.feedback('path_rank_2', F.MENU_SELECT, frame, menu_entry=mu.PREFER))
            flood.publish(junk)
        after = self.display.wait(lambda d: d.feedback_count == before.feedback_count + 1 and
                                  d.rejected_messages >= before.rejected_messages + 3000, STEP_TIMEOUT,
                                  'the click learned and the flood rejected')
        self.assertEqual(after.rejected_messages, before.rejected_messages + 3000)
        self.assertEqual(mu.latest_weight_version(self.profile), version + 1)

    def test_4_next_task_skips_a_broken_task_file(self):
        before = self.display.get()
        self.send(mu.feedback('task_menu', F.MENU_SELECT, before.scene.header.frame_id, menu_entry=mu.NEXT_TASK))
        after = self.display.wait(lambda d: d.task_index == 2 and 'bad_task.yaml' in d.last_status.message, 300.0,
                                  'the third task, the broken second one skipped')
        self.assertIn('bad_task.yaml', after.last_status.message)
        self.assertIn('duplicate key', after.last_status.message)
        self.assertNotEqual(after.scene.id, before.scene.id)
        self.assertEqual(after.feedback_count, 0)
        self.assertEqual(len(after.top), 3)
        mu.remove_learner_store()  # the last test: the store is no longer needed


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'markers_feedback', MarkerFeedbackTest, sys.argv)
