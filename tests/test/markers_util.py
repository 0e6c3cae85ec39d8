# Helpers of the marker / simulated-Baxter / Rviz rostests (markers_*, baxter_*, rviz_*): waiting on latched state
# topics, feedback messages built the way Rviz builds them, learner weight versions, URDF joint limits.
import math
import shutil
import threading
import time
import xml.etree.ElementTree as ElementTree

import rospy
from coactive_msgs.msg import DisplayState, ExecutionState
from coactive_msgs.srv import GetWeights, GetWeightsRequest
from geometry_msgs.msg import Pose
from rosgraph_msgs.msg import Log
from visualization_msgs.msg import InteractiveMarkerFeedback

PREFER, NEXT_TASK, SUBMIT, DISCARD, EXECUTE = 1, 2, 3, 4, 5


class Latest(object):
    """Keeps the latest message of a topic; wait() polls a predicate on it."""

    def __init__(self, topic, msg_type, keep_history=False):
        self._lock = threading.Lock()
        self._msg = None
        self._history = [] if keep_history else None
        self._sub = rospy.Subscriber(topic, msg_type, self._callback, queue_size=100)

    def _callback(self, msg):
        with self._lock:
            self._msg = msg
            if self._history is not None:
                self._history.append(msg)

    def get(self):
        with self._lock:
            return self._msg

    def wait(self, predicate, timeout, what):
        deadline = time.time() + timeout
        while not rospy.is_shutdown() and time.time() < deadline:
            msg = self.get()
            if msg is not None and predicate(msg):
                return msg
            time.sleep(0.02)
        raise AssertionError('timed out after %.0f s waiting for %s (last: %s)' % (timeout, what, _short(self.get())))

    def history(self):
        """Every message received so far, oldest first (needs keep_history)."""
        with self._lock:
            return list(self._history)

    def wait_any(self, predicate, timeout, what):
        """Like wait(), but over every message received so far (needs keep_history)."""
        deadline = time.time() + timeout
        while not rospy.is_shutdown() and time.time() < deadline:
            with self._lock:
                found = [m for m in self._history if predicate(m)]
            if found:
                return found[0]
            time.sleep(0.02)
        raise AssertionError('timed out after %.0f s waiting for %s (last: %s)' % (timeout, what, _short(self.get())))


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


def remove_temporary(path):
    """Deletes a directory a .test file made under /tmp (name /tmp/coactive_*); anything else is kept."""
    if path and path.startswith('/tmp/coactive_'):
        shutil.rmtree(path, ignore_errors=True)


def remove_learner_store():
    """Deletes the running learner's store when it is a temporary one; call it once a test has passed, so that a
    failing test leaves its store for inspection."""
    remove_temporary(rospy.get_param('/coactive_learner/store_dir', ''))
