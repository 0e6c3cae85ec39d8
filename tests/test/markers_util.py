# Helpers of the marker / simulated-Baxter / Rviz rostests (markers_*, baxter_*, rviz_*): waiting on latched state
# topics, feedback messages built the way Rviz builds them, learner weight versions, URDF joint limits.
import math
import os
import shutil
import threading
import time
import xml.etree.ElementTree as ElementTree

import rosnode
import rospy
from coactive_msgs.msg import DisplayState, ExecutionState
from coactive_msgs.srv import GetWeights, GetWeightsRequest
from geometry_msgs.msg import Pose
from rosgraph_msgs.msg import Log
from visualization_msgs.msg import InteractiveMarkerFeedback

PREFER, NEXT_TASK, SUBMIT, DISCARD, EXECUTE, SHOW_OTHERS = 1, 2, 3, 4, 5, 6


class Latest(object):
    """Keeps the latest message of a topic; wait() blocks until a message satisfies a predicate (woken by each
    message, no polling)."""

    def __init__(self, topic, msg_type, keep_history=False):
        self._changed = threading.Condition()
        self._msg = None
        self._count = 0
        self._history = [] if keep_history else None
        self._sub = rospy.Subscriber(topic, msg_type, self._callback, queue_size=100)

    def _callback(self, msg):
        with self._changed:
            self._msg = msg
            self._count += 1
            if self._history is not None:
                self._history.append(msg)
            self._changed.notify_all()

    def get(self):
        with self._changed:
            return self._msg

    def _wait_for(self, find, timeout, what):
        deadline = time.time() + timeout
        with self._changed:
            while not rospy.is_shutdown():
                found = find()
                if found is not None:
                    return found
                left = deadline - time.time()
                if left <= 0:
                    break
                self._changed.wait(min(left, 1.0))  # wakes on every message; 1 s only to notice a shutdown
            last = self._msg
        raise AssertionError('timed out after %.0f s waiting for %s (last: %s)' % (timeout, what, _short(last)))

    def wait(self, predicate, timeout, what):
        return self._wait_for(lambda: self._msg if self._msg is not None and predicate(self._msg) else None,
                              timeout, what)

    def history(self):
        """Every message received so far, oldest first (needs keep_history)."""
        with self._changed:
            return list(self._history)

    def wait_any(self, predicate, timeout, what):
        """Like wait(), but over every message received so far (needs keep_history)."""
        return self._wait_for(lambda: next((m for m in self._history if predicate(m)), None), timeout, what)

    def wait_settled(self, value, tolerance, messages, timeout, what):
        """Waits until the last `messages` messages seen have value(msg) (a number) within `tolerance` of each other,
        and returns the newest: a quantity that stopped moving, judged on the messages, not on a clock."""
        window, seen = [], [None]

        def find():
            if self._count != seen[0]:
                seen[0] = self._count
                window.append(value(self._msg))
            recent = window[-messages:]
            return self._msg if len(recent) == messages and max(recent) - min(recent) <= tolerance else None

        with self._changed:
            seen[0] = self._count
        return self._wait_for(find, timeout, what)


def wait_for_subscribers(publisher, timeout=30.0):
    """Blocks until `publisher` has a subscriber (a message published before that is lost)."""
    deadline = time.time() + timeout
    while publisher.get_num_connections() == 0:
        if time.time() > deadline:
            raise AssertionError('no subscriber to %s after %.0f s' % (publisher.resolved_name, timeout))
        time.sleep(0.05)


def _short(msg):
    if isinstance(msg, DisplayState):
        return 'task %d rev %d feedback %d msgs %d rejected %d status %d %s' % (
            msg.task_index, msg.revision, msg.feedback_count, msg.feedback_messages, msg.rejected_messages,
            msg.last_status.code, msg.last_status.message)
    if isinstance(msg, ExecutionState):
        return 'exec %d state %d progress %.2f corrections %d status %d %s' % (
            msg.execution_id, msg.state, msg.progress, msg.corrections, msg.last_status.code, msg.last_status.message)
    return str(msg)[:200]


class RosoutWatcher(object):
    """Collects /rosout messages of one node."""

    def __init__(self, node):
        self._lock = threading.Lock()
        self._node = node
        self.messages = []
        self._sub = rospy.Subscriber('/rosout', Log, self._callback, queue_size=1000)

    def _callback(self, msg):
        if msg.name == self._node:
            with self._lock:
                self.messages.append(msg)

    def wait_for(self, text, level, timeout):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self._lock:
                if any(text in m.msg and m.level == level for m in self.messages):
                    return True
            time.sleep(0.05)
        return False


def feedback(marker, event, frame, pose=None, menu_entry=0, control='menu'):
    """An InteractiveMarkerFeedback as Rviz publishes it for a frame-locked marker (header stamp 0)."""
    f = InteractiveMarkerFeedback()
    f.header.frame_id = frame
    f.client_id = '/rviz/InteractiveMarkers'
    f.marker_name = marker
    f.control_name = control
    f.event_type = event
    f.pose = pose if pose is not None else Pose()
    if pose is None:
        f.pose.orientation.w = 1.0
    f.menu_entry_id = menu_entry
    f.mouse_point_valid = False
    return f


def latest_weight_version(profile):
    rospy.wait_for_service('/coactive_learner/get_weights', 30.0)
    get = rospy.ServiceProxy('/coactive_learner/get_weights', GetWeights)
    response = get(GetWeightsRequest(profile=profile, version=0, latest=True))
    return response.latest_version if response.status.code == 0 else 0


def joint_limits(urdf_xml):
    """{joint: (lower, upper)} of the URDF's revolute and prismatic joints."""
    limits = {}
    for joint in ElementTree.fromstring(urdf_xml).iter('joint'):
        limit = joint.find('limit')
        if joint.get('type') in ('revolute', 'prismatic') and limit is not None:
            limits[joint.get('name')] = (float(limit.get('lower', '0')), float(limit.get('upper', '0')))
    return limits


def distance(a, b):
    return math.sqrt((a.x - b.x) ** 2 + (a.y - b.y) ** 2 + (a.z - b.z) ** 2)


def wait_for_outputs(test, path, node, seconds):
    """Waits until `path` exists and the node `node` (e.g. '/demo_user') has exited, at most `seconds` in all; fails
    `test` (a unittest.TestCase) naming what did not happen."""
    deadline = time.time() + seconds
    while time.time() < deadline and not os.path.exists(path):
        time.sleep(0.5)
    test.assertTrue(os.path.exists(path), 'no ' + path)
    while time.time() < deadline and node in rosnode.get_node_names():
        time.sleep(0.5)
    test.assertNotIn(node, rosnode.get_node_names(), node + ' did not exit')


def remove_temporary(path):
    """Deletes a directory a .test file made under /tmp (name /tmp/coactive_*); anything else is kept."""
    if path and path.startswith('/tmp/coactive_'):
        shutil.rmtree(path, ignore_errors=True)


def remove_learner_store():
    """Deletes the running learner's store when it is a temporary one; call it once a test has passed, so that a
    failing test leaves its store for inspection."""
    remove_temporary(rospy.get_param('/coactive_learner/store_dir', ''))


def distance_to_polyline(q, points):
    """Largest-joint distance from configuration q to the nearest straight segment of `points` (configurations)."""
    best = float('inf')
    for a, b in zip(points, points[1:]):
        d = [y - x for x, y in zip(a, b)]
        length = sum(v * v for v in d)
        t = 0.0 if length == 0 else max(0.0, min(1.0, sum((qi - ai) * di for qi, ai, di in zip(q, a, d)) / length))
        best = min(best, max(abs(qi - (ai + t * di)) for qi, ai, di in zip(q, a, d)))
    return best
