#!/usr/bin/python3
"""rostest: executor_node forwards an execute_trajectory request to a FollowJointTrajectory action server as one
goal (joint names mapped, times scaled by the speed, velocities kept consistent), reports progress and FINISHED;
an aborted goal ends ABORTED with the controller's error; a new request preempts the running one; ~cancel
preempts; a trajectory whose joints do not match the controller is refused and nothing is sent."""
import sys
import threading
import unittest

import rospy
import rostest
from coactive_msgs.msg import ExecutionState, Scene, Status, Trajectory
from coactive_msgs.srv import ExecuteTrajectory, ExecuteTrajectoryRequest
from std_msgs.msg import Header
from std_srvs.srv import Trigger
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint


def trajectory(name, joints=('a', 'b'), duration=1.0, end=1.0, points=6):
    t = Trajectory(id=name, scene_id='executor/test')
    t.joint_trajectory.joint_names = list(joints)
    for i in range(points):
        s = float(i) / (points - 1)
        t.joint_trajectory.points.append(JointTrajectoryPoint(
            positions=[end * s] * len(joints), velocities=[end / duration] * len(joints),
            accelerations=[0.0] * len(joints), time_from_start=rospy.Duration(duration * s)))
    return t


class Executor(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('executor_test')
        rospy.wait_for_service('/coactive_executor/execute_trajectory', timeout=60)
        cls.execute = rospy.ServiceProxy('/coactive_executor/execute_trajectory', ExecuteTrajectory)
        cls.cancel = rospy.ServiceProxy('/coactive_executor/cancel', Trigger)
        cls.lock = threading.Lock()
        cls.states, cls.goals = [], []
        rospy.Subscriber('/coactive_executor/state', ExecutionState, lambda m: cls.record(cls.states, m))
        rospy.Subscriber('/fake_arm/last_goal', JointTrajectory, lambda m: cls.record(cls.goals, m))

    @classmethod
    def record(cls, into, message):
        with cls.lock:
            into.append(message)

    def wait_state(self, execution, state, timeout=30.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < deadline:
            with self.lock:
                for s in self.states:
                    if s.execution_id == execution and s.state == state:
                        return s
            rospy.sleep(0.05)
        with self.lock:
            last = [(s.execution_id, s.state, s.last_status.message) for s in self.states[-5:]]
        self.fail('execution %d never reached state %d (last states: %s)' % (execution, state, last))

    def run_request(self, t, speed=0.0):
        response = self.execute(ExecuteTrajectoryRequest(scene=Scene(id='executor/test', header=Header(frame_id='base')),
                                                         trajectory=t, speed=speed))
        return response

    def test_executes_with_mapped_joints_scaled_timing_and_progress(self):
        response = self.run_request(trajectory('fine', duration=1.0), speed=2.0)
        self.assertEqual(response.status.code, Status.OK, response.status.message)
        done = self.wait_state(response.execution_id, ExecutionState.FINISHED)
        self.assertAlmostEqual(done.progress, 1.0)
        with self.lock:
            progress = [s.progress for s in self.states if s.execution_id == response.execution_id and
                        s.state == ExecutionState.EXECUTING]
            goal = self.goals[-1]
        self.assertTrue(any(0.0 < p < 1.0 for p in progress), 'feedback reported progress: %s' % progress)
        self.assertEqual(list(goal.joint_names), ['fake_a', 'fake_b'])
        self.assertAlmostEqual(goal.points[-1].time_from_start.to_sec(), 0.5, places=6)  # speed 2
        self.assertAlmostEqual(goal.points[2].velocities[0], 2.0, places=6)  # 1 rad/s at speed 1

    def test_an_aborted_goal_ends_aborted_with_the_controller_error(self):
        response = self.run_request(trajectory('too_far', end=3.0))
        self.assertEqual(response.status.code, Status.OK)
        aborted = self.wait_state(response.execution_id, ExecutionState.ABORTED)
        self.assertIn('PATH_TOLERANCE_VIOLATED', aborted.last_status.message)
        self.assertIn('fake_a left its path tolerance', aborted.last_status.message)

    def test_a_new_request_preempts_and_cancel_preempts(self):
        first = self.run_request(trajectory('long', duration=20.0))
        rospy.sleep(0.5)
        second = self.run_request(trajectory('next', duration=1.0))
        replaced = self.wait_state(first.execution_id, ExecutionState.ABORTED)
        self.assertIn('replaced by a new request', replaced.last_status.message)
        self.wait_state(second.execution_id, ExecutionState.FINISHED)
        third = self.run_request(trajectory('cancelled', duration=20.0))
        rospy.sleep(0.5)
        self.assertTrue(self.cancel().success)
        cancelled = self.wait_state(third.execution_id, ExecutionState.ABORTED)
        self.assertIn('PREEMPTED', cancelled.last_status.message)
        self.assertFalse(self.cancel().success, 'nothing left to cancel')

    def test_wrong_joints_are_refused_and_nothing_is_sent(self):
        rospy.sleep(0.5)
        with self.lock:
            goals_before = len(self.goals)
        response = self.run_request(trajectory('wrong', joints=('a', 'c')))
        self.assertEqual(response.status.code, Status.UNKNOWN_JOINT, response.status.message)
        self.assertIn("'c'", response.status.message)
        rospy.sleep(0.5)
        with self.lock:
            self.assertEqual(len(self.goals), goals_before)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'executor', Executor, sys.argv)
