#!/usr/bin/python3
"""rostest: executor_node's correction recorder with the simulated Baxter as the robot (through its
FollowJointTrajectory action). While the trajectory plays, the held topic goes true, a recorded "person" pushes the
wrist for a second and a half, and the held topic goes false: the executor stops the goal, records the joint states,
and on release sends exactly one ZERO_G feedback (the learner's version goes up by one), whose trajectory contains
the demonstrated stretch (the configuration the arm was let go at, and waypoints on the recorded path before it),
differs from the shown one, and is the trajectory the arm then finishes along."""
import sys
import time
import unittest

import rospy
import rostest
from coactive_msgs.msg import ExecutionState
from coactive_msgs.srv import ExecuteTrajectory, ExecuteTrajectoryRequest
from geometry_msgs.msg import WrenchStamped
from sensor_msgs.msg import JointState
from std_msgs.msg import Bool

import coactive
import markers_util as mu
from baxter_zero_g_test import changed_waypoints

S = ExecutionState


def chain_positions(msg, names):
    index = {n: i for i, n in enumerate(msg.name)}
    return [msg.position[index[n]] for n in names]


class Recorder(unittest.TestCase):
    def test_a_held_push_becomes_one_zero_g_correction(self):
        rospy.init_node('zero_g_recorder_test')
        profile = rospy.get_param('~profile')
        scene = coactive.load_task(rospy.get_param('~task'))
        planner, learner = coactive.Planner(), coactive.Learner()
        state = mu.Latest('/coactive_executor/state', ExecutionState, keep_history=True)
        joints = mu.Latest('/joint_states', JointState)
        held = rospy.Publisher('/baxter_sim/grasp', Bool, queue_size=10, latch=True)  # the hand on the cuff
        wrench = rospy.Publisher('/baxter_sim/wrist_wrench', WrenchStamped, queue_size=10)
        rospy.wait_for_service('/coactive_executor/execute_trajectory', 60)
        execute = rospy.ServiceProxy('/coactive_executor/execute_trajectory', ExecuteTrajectory)

        candidates = planner.sample(scene, count=10, seed=3)
        shown = learner.rank(profile, scene, candidates)
        before = shown.weight_version
        played = candidates[shown.order[0]]
        response = execute(ExecuteTrajectoryRequest(profile=profile, scene=scene, trajectory=played, speed=0.5))
        self.assertEqual(response.status.code, 0, response.status.message)
        execution = response.execution_id
        state.wait(lambda s: s.execution_id == execution and s.state == S.EXECUTING and s.progress > 0.3, 60,
                   'a third of the motion played')

        held.publish(Bool(data=True))
        state.wait(lambda s: s.execution_id == execution and s.state == S.HELD, 10, 'the executor holding')
        demonstrated = []
        push = WrenchStamped()
        push.header.frame_id = scene.header.frame_id
        push.wrench.force.z = 8.0  # up, away from the counter and what is on it
        until = time.time() + 1.5
        while time.time() < until:
            push.header.stamp = rospy.Time.now()
            wrench.publish(push)
            demonstrated.append(chain_positions(joints.get(), scene.joint_names))
            time.sleep(0.02)
        time.sleep(0.3)  # the arm settles (the last wrench acts a quarter second)
        let_go = chain_positions(joints.get(), scene.joint_names)
        demonstrated.append(let_go)
        moved = max(abs(a - b) for a, b in zip(demonstrated[0], let_go))
        self.assertGreater(moved, 0.02, 'the push moved the arm')
        held.publish(Bool(data=False))

        resumed = state.wait(lambda s: s.execution_id == execution and s.state != S.HELD and
                             s.state != S.VALIDATING, 60, 'the release handled')
        self.assertEqual(resumed.state, S.EXECUTING, resumed.last_status.message)
        self.assertEqual(resumed.corrections, 1, resumed.last_status.message)
        self.assertEqual(resumed.weight_version, before + 1)
        corrected = resumed.corrected
        self.assertGreater(changed_waypoints(played, corrected), 5)
        # The stretch: the waypoint the arm was let go at, and every corrected waypoint before it that differs from
        # the shown one lies on the recorded path.
        points = [list(p.positions) for p in corrected.joint_trajectory.points]
        release = min(range(len(points)), key=lambda i: max(abs(a - b) for a, b in zip(points[i], let_go)))
        self.assertLess(max(abs(a - b) for a, b in zip(points[release], let_go)), 0.01)
        stretch = [i for i in range(release + 1) if changed_waypoints(
            type(played)(joint_trajectory=type(played.joint_trajectory)(points=[played.joint_trajectory.points[i]])),
            type(played)(joint_trajectory=type(played.joint_trajectory)(points=[corrected.joint_trajectory.points[i]])))]
        self.assertGreaterEqual(len(stretch), 1)
        for i in stretch:
            self.assertLess(mu.distance_to_polyline(points[i], demonstrated), 0.01,
                            'waypoint %d off the demonstration' % i)

        done = state.wait(lambda s: s.execution_id == execution and s.state in (S.FINISHED, S.ABORTED), 120,
                          'the motion finished')
        self.assertEqual(done.state, S.FINISHED, done.last_status.message)
        end = chain_positions(joints.get(), scene.joint_names)
        self.assertLess(max(abs(a - b) for a, b in zip(end, points[-1])), 0.02, 'finished along the correction')
        time.sleep(1.0)
        self.assertEqual(learner.weights(profile).version, before + 1, 'exactly one feedback')


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'zero_g_recorder', Recorder, sys.argv)
