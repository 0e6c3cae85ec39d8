#!/usr/bin/python3
"""A small FollowJointTrajectory action server standing in for a robot's trajectory controller (tests only): it
accepts goals for its ~joints, streams feedback (desired = actual = the goal's path at the elapsed time) at 50 Hz
until the goal's duration has passed, then succeeds. A goal whose first joint ends above ~abort_above is aborted
after its first feedback with PATH_TOLERANCE_VIOLATED; a goal naming other joints is aborted with INVALID_JOINTS;
a cancel preempts. Every accepted goal's trajectory is published on ~last_goal (latched)."""
import actionlib
import rospy
from control_msgs.msg import (FollowJointTrajectoryAction, FollowJointTrajectoryFeedback,
                              FollowJointTrajectoryResult)
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint


class FakeController(object):
    def __init__(self):
        self.joints = rospy.get_param('~joints')
        self.abort_above = rospy.get_param('~abort_above', 2.9)
        self.last_goal = rospy.Publisher('~last_goal', JointTrajectory, queue_size=1, latch=True)
        self.server = actionlib.SimpleActionServer('~follow_joint_trajectory', FollowJointTrajectoryAction,
                                                   execute_cb=self.execute, auto_start=False)
        self.server.start()

    def execute(self, goal):
        trajectory = goal.trajectory
        self.last_goal.publish(trajectory)
        if sorted(trajectory.joint_names) != sorted(self.joints):
            self.server.set_aborted(FollowJointTrajectoryResult(
                error_code=FollowJointTrajectoryResult.INVALID_JOINTS, error_string='joints do not match'))
            return
        points = trajectory.points
        duration = points[-1].time_from_start.to_sec()
        start = rospy.Time.now()
        rate = rospy.Rate(50)
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                self.server.set_preempted(FollowJointTrajectoryResult(error_string='cancelled'))
                return
            elapsed = (rospy.Time.now() - start).to_sec()
            point = [p for p in points if p.time_from_start.to_sec() <= elapsed][-1]
            here = JointTrajectoryPoint(positions=point.positions, time_from_start=rospy.Duration(elapsed))
            self.server.publish_feedback(FollowJointTrajectoryFeedback(
                joint_names=trajectory.joint_names, desired=here, actual=here, error=JointTrajectoryPoint()))
            if points[-1].positions[0] > self.abort_above:
                self.server.set_aborted(FollowJointTrajectoryResult(
                    error_code=FollowJointTrajectoryResult.PATH_TOLERANCE_VIOLATED,
                    error_string='%s left its path tolerance' % trajectory.joint_names[0]))
                return
            if elapsed >= duration:
                self.server.set_succeeded(FollowJointTrajectoryResult(error_code=FollowJointTrajectoryResult.SUCCESSFUL))
                return
            rate.sleep()


if __name__ == '__main__':
    rospy.init_node('fake_trajectory_controller')
    FakeController()
    rospy.spin()
