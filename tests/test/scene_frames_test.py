#!/usr/bin/python3
"""rostest: a Scene given at run time on the marker server's ~set_scene, with its poses in a frame only TF knows
(a camera on a static transform) and its start left to /joint_states, is planned in the base link and gives the same
candidates, scores and ranking as the same scene sent in the base link with its start; a frame TF does not know and
a joint no joint state carries are refused by name, the task shown stays, and the server goes on serving."""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from coactive_msgs.msg import DisplayState, Status
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import JointState
from tf2_msgs.msg import TFMessage

import coactive
from markers_util import Latest

CAMERA = 'camera_optical'
# base -> camera: moved and turned about a skew axis, so that no coordinate maps onto itself
CAMERA_T = (0.731, -0.2213, 1.0471)
_AXIS = (0.3, -0.5, 0.8)
_N = math.sqrt(sum(a * a for a in _AXIS))
CAMERA_Q = tuple([math.sin(0.415) * a / _N for a in _AXIS] + [math.cos(0.415)])


def q_mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def q_conj(q):
    return (-q[0], -q[1], -q[2], q[3])


def rotate(q, v):
    x, y, z, _ = q_mul(q_mul(q, (v[0], v[1], v[2], 0.0)), q_conj(q))
    return (x, y, z)


def to_camera(pose):
    """`pose` (in the base link) in the camera frame, in place."""
    inv = q_conj(CAMERA_Q)
    p = pose.position
    x, y, z = rotate(inv, (p.x - CAMERA_T[0], p.y - CAMERA_T[1], p.z - CAMERA_T[2]))
    p.x, p.y, p.z = x, y, z
    o = pose.orientation
    o.x, o.y, o.z, o.w = q_mul(inv, (o.x, o.y, o.z, o.w))


def pose_tuple(pose):
    p, o = pose.position, pose.orientation
    return (p.x, p.y, p.z, o.x, o.y, o.z, o.w)


def candidates(state):
    return [(t.id, tuple(tuple(pt.positions) for pt in t.joint_trajectory.points)) for t in state.ranked]


class SceneFrames(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('scene_frames_test', anonymous=True)
        cls.display = Latest('/coactive_markers/display_state', DisplayState)
        cls.display.wait(lambda s: s.num_candidates > 0, 240, 'the first task shown')
        cls.markers = coactive.Markers(timeout=60.0)
        cls.scene = coactive.load_task(rospy.get_param('~task'))
        cls.publish_camera()
        cls.joint_pub = rospy.Publisher('/joint_states', JointState, queue_size=10)
        cls.publishing = True
        threading.Thread(target=cls.publish_joints, daemon=True).start()

    @classmethod
    def publish_camera(cls):
        cls.tf_pub = rospy.Publisher('/tf_static', TFMessage, queue_size=1, latch=True)
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = cls.scene.header.frame_id
        t.child_frame_id = CAMERA
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = CAMERA_T
        r = t.transform.rotation
        r.x, r.y, r.z, r.w = CAMERA_Q
        cls.tf_pub.publish(TFMessage(transforms=[t]))

    @classmethod
    def publish_joints(cls):
        """The robot's joint states: its own order, a joint outside the chain, 20 Hz."""
        names = list(reversed(cls.scene.joint_names)) + ['head_pan']
        positions = list(reversed(cls.scene.start_positions)) + [0.3]
        rate = rospy.Rate(20)
        while cls.publishing and not rospy.is_shutdown():
            cls.joint_pub.publish(JointState(name=names, position=positions))
            rate.sleep()

    def set_scene(self, scene, **kwargs):
        since = rospy.Time.now()
        resolved = self.markers.set_scene(scene, **kwargs)
        state = self.display.wait(lambda s: s.header.stamp >= since and s.task_file == 'set_scene'
                                  and s.scene.id == scene.id, 60, 'the scene shown')
        return resolved, state

    def camera_scene(self):
        scene = coactive.load_task(rospy.get_param('~task'))
        for o in scene.objects:
            to_camera(o.pose)
        to_camera(scene.goal_pose)
        scene.header.frame_id = CAMERA
        scene.start_positions = []
        return scene

    def test_1_a_camera_frame_scene_gives_the_base_frame_candidates(self):
        base_resolved, base_state = self.set_scene(self.scene, seed=7)
        self.assertEqual(base_resolved.header.frame_id, self.scene.header.frame_id)
        self.assertEqual(base_state.last_status.code, Status.OK, base_state.last_status.message)
        self.assertGreaterEqual(base_state.num_candidates, 20)

        camera = self.camera_scene()
        self.assertGreater(abs(camera.objects[0].pose.position.x - self.scene.objects[0].pose.position.x), 0.01)
        resolved, state = self.set_scene(camera, seed=7, timeout=5.0)
        self.assertEqual(resolved.header.frame_id, self.scene.header.frame_id)
        self.assertEqual(list(resolved.start_positions), list(self.scene.start_positions))
        for a, b in zip(resolved.objects, base_resolved.objects):
            self.assertEqual(pose_tuple(a.pose), pose_tuple(b.pose), a.id)
        self.assertEqual(pose_tuple(resolved.goal_pose), pose_tuple(base_resolved.goal_pose))
        for a, b in zip(resolved.objects, self.scene.objects):  # and the poses are the task's, to the nanometre
            for u, v in zip(pose_tuple(a.pose)[:3], pose_tuple(b.pose)[:3]):
                self.assertAlmostEqual(u, v, delta=1e-9)
        self.assertEqual(state.last_status.code, Status.OK, state.last_status.message)
        self.assertEqual(candidates(state), candidates(base_state))
        self.assertEqual(list(state.ranked_scores), list(base_state.ranked_scores))
        self.assertEqual(state.scene.header.frame_id, self.scene.header.frame_id)

    def test_2_an_unknown_frame_is_refused_and_the_task_shown_stays(self):
        before = self.display.get()
        scene = self.camera_scene()
        scene.header.frame_id = 'no_such_frame'
        with self.assertRaises(coactive.CoactiveError) as error:
            self.markers.set_scene(scene, timeout=0.5)
        self.assertEqual(error.exception.code, Status.UNKNOWN_FRAME)
        self.assertIn('no_such_frame', error.exception.message)
        state = self.display.wait(lambda s: s.last_status.code == Status.UNKNOWN_FRAME, 10, 'the refusal shown')
        self.assertEqual(candidates(state), candidates(before))

    def test_3_a_joint_no_joint_state_carries_is_named(self):
        scene = self.camera_scene()
        scene.joint_names = list(scene.joint_names[:-1]) + ['right_w9']
        started = time.time()
        with self.assertRaises(coactive.CoactiveError) as error:
            self.markers.set_scene(scene, timeout=0.5)
        self.assertLess(time.time() - started, 10.0)
        self.assertEqual(error.exception.code, Status.UNKNOWN_JOINT)
        self.assertIn('right_w9', error.exception.message)
        self.assertNotIn(self.scene.joint_names[0] + ',', error.exception.message)

    def test_4_the_server_goes_on_serving(self):
        scene = self.camera_scene()
        resolved, state = self.set_scene(scene, seed=8)
        self.assertEqual(state.last_status.code, Status.OK, state.last_status.message)
        self.assertEqual(resolved.header.frame_id, self.scene.header.frame_id)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'scene_frames', SceneFrames, sys.argv)
