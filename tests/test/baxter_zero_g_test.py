#!/usr/bin/python3
# Simulated Baxter zero-G through the stack's robot interface (executor_node over the FollowJointTrajectory action):
# while it plays the top trajectory, the wrist is grasped (the executor stops the goal and records), a wrench is
# applied for one second (forward; the wrist moves along it, within the joint limits, collision-free, and the rest
# of the motion is deformed with it, shown on the executor's ~trajectory), then released: the planner validates the
# deformation, the learner accepts it as ZERO_G feedback, and the robot finishes along that trajectory, which differs
# from the shown one on many waypoints and moves the pushed one the way it was pushed; the marker server takes the
# correction up. Then the same through the Rviz cuff marker (press, drag, let go).
import copy
import math
import sys
import time
import unittest

import rospy
import rostest
from coactive_msgs.msg import DisplayState, ExecutionState, Trajectory
from geometry_msgs.msg import WrenchStamped
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool
from visualization_msgs.msg import InteractiveMarkerFeedback

import markers_util as mu

S = ExecutionState


def changed_waypoints(a, b):
    """Waypoints at which two trajectories' joint positions differ."""
    return sum(1 for p, q in zip(a.joint_trajectory.points, b.joint_trajectory.points)
               if max(abs(x - y) for x, y in zip(p.positions, q.positions)) > 1e-4)


def distance_to_path(q, trajectory):
    """Largest-joint distance from configuration q to the nearest straight segment of the trajectory's path."""
    return mu.distance_to_polyline(q, [p.positions for p in trajectory.joint_trajectory.points])


class ZeroGTest(unittest.TestCase):
    def test_grasp_push_release(self):
        rospy.init_node('baxter_zero_g_test')
        profile = rospy.get_param('~profile')
        limits = mu.joint_limits(rospy.get_param('/robot_description'))
        robot = mu.Latest('/coactive_executor/state', ExecutionState, keep_history=True)
        arm = mu.Latest('/baxter_sim/state', ExecutionState)  # the simulation itself: collisions
        display = mu.Latest('/coactive_markers/display_state', DisplayState)
        joints = mu.Latest('/joint_states', JointState, keep_history=True)
        grasp = rospy.Publisher('/baxter_sim/grasp', Bool, queue_size=10, latch=True)
        wrench_pub = rospy.Publisher('/baxter_sim/wrist_wrench', WrenchStamped, queue_size=10)

        live = mu.Latest('/coactive_executor/trajectory', Trajectory, keep_history=True)
        shown = display.wait(lambda d: d.robot_execution_id > 0, 300.0, 'the top trajectory sent to the robot')
        execution = shown.robot_execution_id
        self.assertEqual(shown.top[0].id, shown.executed_trajectory_id)
        played = shown.top[0]
        version = mu.latest_weight_version(profile)
        playing = robot.wait(lambda s: s.execution_id == execution and s.state == S.EXECUTING and s.progress > 0.3,
                             120.0, 'playback past 30 %')
        state = joints.wait(lambda j: len(j.name) > 7, 10.0, 'joint_states with every joint')
        self.assertIn('left_s0', state.name)  # joints outside the chain are published too
        self.assertIn('head_pan', state.name)

        grasp.publish(Bool(data=True))
        held = robot.wait(lambda s: s.state == S.HELD, 30.0, 'HELD after the grasp')
        paused_at = held.time_from_start
        start = held.tool_pose.position
        # Push the wrist forward, away from the body (8 N along the base's x axis); lifting it here would swing the
        # elbow into the head, and the planner would rightly narrow the correction to a few waypoints.
        axis = 0
        force = (8.0, 0.0, 0.0)
        wrench = WrenchStamped()
        wrench.header.frame_id = 'base'
        wrench.wrench.force.x, wrench.wrench.force.y, wrench.wrench.force.z = force
        rate = rospy.Rate(50)
        t_end = time.time() + 1.0
        while time.time() < t_end:
            wrench.header.stamp = rospy.Time.now()
            wrench_pub.publish(wrench)
            s = robot.get()
            self.assertEqual(s.state, S.HELD)
            self.assertFalse(arm.get().in_collision)
            for name, q in zip(s.joint_names, s.positions):
                lower, upper = limits[name]
                self.assertTrue(lower - 1e-9 <= q <= upper + 1e-9, '%s = %f outside [%f, %f]' % (name, q, lower, upper))
            rate.sleep()
        # The wrench times out; the arm stays where it was pushed.
        pushed = robot.wait_settled(lambda s: s.tool_pose.position.x, 1e-5, 10, 30.0, 'the wrist at rest')
        self.assertAlmostEqual(pushed.time_from_start, paused_at, places=9, msg='playback must pause while held')
        moved = [pushed.tool_pose.position.x - start.x, pushed.tool_pose.position.y - start.y,
                 pushed.tool_pose.position.z - start.z]
        length = math.sqrt(sum(m * m for m in moved))
        self.assertGreater(moved[axis], 0.03, 'the wrist should move along the wrench, moved %s' % moved)
        self.assertGreater(moved[axis] / length, 0.8, 'the wrist should move along the wrench, moved %s' % moved)

        deformed_live = live.wait_any(lambda t: t.id == played.id + '_held', 10.0, 'the deformed rest of the motion')
        self.assertGreater(changed_waypoints(deformed_live, played), 5)

        grasp.publish(Bool(data=False))
        resumed = robot.wait_any(
            lambda s: s.execution_id == execution and s.state in (S.EXECUTING, S.FINISHED) and s.corrections == 1,
            120.0, 'the correction validated and playback resumed')
        self.assertEqual(resumed.last_status.code, 0, resumed.last_status.message)
        self.assertEqual(resumed.weight_version, version + 1)
        self.assertEqual(mu.latest_weight_version(profile), version + 1)
        self.assertNotEqual(resumed.trajectory_id, playing.trajectory_id)
        finished = robot.wait_any(lambda s: s.state == S.FINISHED and s.execution_id == execution, 120.0,
                                  'playback finished')
        self.assertAlmostEqual(finished.progress, 1.0, places=6)
        # The correction: the whole rest of the motion, not one waypoint; the pushed waypoint went forward like the
        # push.
        corrected = resumed.corrected
        self.assertEqual(corrected.id, resumed.trajectory_id)
        self.assertGreater(changed_waypoints(corrected, played), 5, resumed.last_status.message)
        k = min(range(len(corrected.tool_poses)),
                key=lambda i: mu.distance(corrected.tool_poses[i].position, pushed.tool_pose.position))
        self.assertLess(mu.distance(corrected.tool_poses[k].position, pushed.tool_pose.position), 0.01)
        self.assertGreater(corrected.tool_poses[k].position.x - played.tool_poses[k].position.x, 0.02)
        # ... and the robot finished along it: every state after the release lies on the corrected joint path.
        after_release = [s for s in robot.history() if s.execution_id == execution and s.trajectory_id == corrected.id]
        self.assertTrue(after_release)
        for s in after_release:
            self.assertLess(distance_to_path(s.positions, corrected), 1e-3, 'off the corrected trajectory')
        # The arm reached the corrected goal (the marker server may play the next top right after, so look back).
        goal = corrected.joint_trajectory.points[-1].positions
        names = corrected.joint_trajectory.joint_names
        self.assertTrue(any(max(abs(j.position[j.name.index(n)] - g) for n, g in zip(names, goal)) < 1e-6
                            for j in joints.history()), 'the arm never reached the corrected goal')
        taken = display.wait(lambda d: d.feedback_count == 1, 60.0, 'the marker server took the correction up')
        self.assertIn(resumed.trajectory_id, [t.id for t in taken.ranked])

        # The Rviz cuff marker: pressing it takes the wrist, dragging it sets a wrist target the arm follows, letting
        # go releases (and the correction goes the same way).
        cuff = rospy.Publisher('/baxter_sim/cuff/feedback', InteractiveMarkerFeedback, queue_size=10)
        server = rospy.Publisher('/coactive_markers/feedback', InteractiveMarkerFeedback, queue_size=10)
        mu.wait_for_subscribers(cuff)
        mu.wait_for_subscribers(server)
        before = display.get()
        server.publish(mu.feedback('path_rank_1', InteractiveMarkerFeedback.MENU_SELECT, 'base', menu_entry=mu.EXECUTE))
        replay = display.wait(lambda d: d.robot_execution_id != before.robot_execution_id, 60.0, 'a new execution')
        robot.wait(lambda s: s.execution_id == replay.robot_execution_id and s.state == S.EXECUTING and
                   s.progress > 0.3, 120.0, 'the replay past 30 %')
        now = robot.get()
        cuff.publish(mu.feedback('cuff', InteractiveMarkerFeedback.MOUSE_DOWN, 'base', pose=now.tool_pose, control='hold'))
        held = robot.wait(lambda s: s.state == S.HELD, 30.0, 'HELD after pressing the cuff')
        target = copy.deepcopy(held.tool_pose)
        target.position.z += 0.05
        cuff.publish(mu.feedback('cuff', InteractiveMarkerFeedback.POSE_UPDATE, 'base', pose=target, control='hold'))
        robot.wait(lambda s: s.tool_pose.position.z - held.tool_pose.position.z > 0.01, 30.0, 'the wrist rising')
        followed = robot.wait_settled(lambda s: s.tool_pose.position.z, 1e-5, 10, 30.0, 'the wrist servo settled')
        self.assertEqual(followed.state, S.HELD)
        self.assertFalse(arm.get().in_collision)
        self.assertGreater(followed.tool_pose.position.z - held.tool_pose.position.z, 0.025,
                           'the wrist should follow the dragged cuff up (%.3f m from the target)' %
                           mu.distance(followed.tool_pose.position, target.position))
        cuff.publish(mu.feedback('cuff', InteractiveMarkerFeedback.MOUSE_UP, 'base', pose=target, control='hold'))
        robot.wait_any(lambda s: s.execution_id == replay.robot_execution_id and s.corrections == 1 and
                       s.state in (S.EXECUTING, S.FINISHED), 120.0, 'the cuff correction validated')
        mu.remove_learner_store()


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'baxter_zero_g', ZeroGTest, sys.argv)
