#!/usr/bin/python3
"""rostest: a ~1 KB request whose float64[] length field claims 2^28 values is refused with REQUEST_TOO_LARGE by
learner_node and planner_node without either node's resident memory growing by more than 50 MB; a request above
each node's ~max_request_bytes is refused before it is decoded; both nodes serve normally afterwards. The requests
are sent over raw TCPROS, because a ROS client library would never write a length field that lies."""
import io
import socket
import struct
import sys
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from coactive_msgs.msg import Scene, SceneObject, Status
from coactive_msgs.srv import (CompleteTrajectory, CompleteTrajectoryRequest, GetWeights, SetWeights,
                               SetWeightsRequest)
from shape_msgs.msg import SolidPrimitive
from trajectory_msgs.msg import JointTrajectoryPoint

CLAIM = 1 << 28
MAX_GROWTH_KB = 50 * 1024


def rss_kb(pid):
    with open('/proc/%d/status' % pid) as f:
        for line in f:
            if line.startswith('VmRSS:'):
                return int(line.split()[1])
    raise RuntimeError('no VmRSS for pid %d' % pid)


def node_pid(name):
    master = xmlrpc.client.ServerProxy(rosgraph.get_master_uri())
    _, _, uri = master.lookupNode('/oversized_requests_test', name)
    _, _, pid = xmlrpc.client.ServerProxy(uri).getPid('/oversized_requests_test')
    return pid


def raw_call(service, md5sum_type, body):
    """Sends `body` (the serialised request, any bytes) to a service over TCPROS; returns (ok byte, response bytes)."""
    master = xmlrpc.client.ServerProxy(rosgraph.get_master_uri())
    _, _, uri = master.lookupService('/oversized_requests_test', service)
    host, port = uri[len('rosrpc://'):].split(':')
    fields = ['callerid=/oversized_requests_test', 'service=' + service, 'md5sum=' + md5sum_type._md5sum,
              'persistent=0']
    header = b''.join(struct.pack('<I', len(f)) + f.encode() for f in fields)
    with socket.create_connection((host, int(port)), timeout=60) as s:
        s.sendall(struct.pack('<I', len(header)) + header)
        (length,) = struct.unpack('<I', receive(s, 4))
        receive(s, length)  # the server's connection header
        s.sendall(struct.pack('<I', len(body)) + body)
        ok = receive(s, 1)[0]
        (length,) = struct.unpack('<I', receive(s, 4))
        return ok, receive(s, length)


def receive(s, n):
    data = b''
    while len(data) < n:
        chunk = s.recv(n - len(data))
        if not chunk:
            raise ConnectionError('connection closed after %d of %d bytes' % (len(data), n))
        data += chunk
    return data


def serialized(message):
    buffer = io.BytesIO()
    message.serialize(buffer)
    return buffer.getvalue()


def lying(body, values):
    """`body` with the length field of the float64[] holding `values` zeros replaced by CLAIM."""
    marker = struct.pack('<I', values) + b'\0' * (8 * values)
    at = body.find(marker)
    assert at >= 0, 'marker array not found'
    return body[:at] + struct.pack('<I', CLAIM) + body[at + 4:]


def status_code(response):
    return response[0]


class OversizedRequests(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('oversized_requests_test')
        for service in ('/coactive_learner/set_weights', '/coactive_planner/complete_trajectory'):
            rospy.wait_for_service(service, timeout=120)

    def check_refused_without_growth(self, node, service, service_type, body):
        pid = node_pid(node)
        before = rss_kb(pid)
        ok, response = raw_call(service, service_type, body)  # answered after the node refused: nothing is pending
        after = rss_kb(pid)
        self.assertEqual(ok, 1, 'the service must answer, not fail the call')
        self.assertEqual(status_code(response), Status.REQUEST_TOO_LARGE, response[:200])
        self.assertLess(after - before, MAX_GROWTH_KB, '%s grew from %d to %d kB' % (node, before, after))
        return response

    def test_learner_refuses_a_lying_length_field(self):
        request = SetWeightsRequest(profile='oversized', object_object=[0.0] * 128, environment=[0.0] * 75)
        body = lying(serialized(request), 128)
        self.assertLess(len(body), 4096)
        response = self.check_refused_without_growth('/coactive_learner', '/coactive_learner/set_weights', SetWeights,
                                                     body)
        self.assertIn(b'268435456', response)
        # 1.6 MB of weights: above ~max_request_bytes (1 MB), refused before decoding.
        big = SetWeightsRequest(profile='oversized', object_object=[0.0] * 100000, environment=[0.0] * 100000)
        body = serialized(big)
        self.assertGreater(len(body), 1000000)
        self.check_refused_without_growth('/coactive_learner', '/coactive_learner/set_weights', SetWeights, body)
        # Nothing was learned, and the node serves on.
        weights = rospy.ServiceProxy('/coactive_learner/get_weights', GetWeights)(profile='oversized', latest=True)
        self.assertEqual(weights.status.code, Status.UNKNOWN_PROFILE)

    def test_planner_refuses_a_lying_length_field_and_an_oversized_request(self):
        request = CompleteTrajectoryRequest()
        request.scene.id = 'oversized'
        request.path.joint_names = ['right_s0']
        request.path.points = [JointTrajectoryPoint(positions=[0.0] * 128)]
        body = lying(serialized(request), 128)
        self.check_refused_without_growth('/coactive_planner', '/coactive_planner/complete_trajectory',
                                          CompleteTrajectory, body)
        # Two megabytes of scene objects: above ~max_request_bytes (1 MB), refused before decoding.
        big = CompleteTrajectoryRequest()
        big.scene.id = 'oversized'
        big.scene.objects = [SceneObject(id='box_%06d' % i, shape=SolidPrimitive(type=SolidPrimitive.BOX,
                                                                                dimensions=[0.1, 0.1, 0.1]))
                             for i in range(20000)]
        body = serialized(big)
        self.assertGreater(len(body), 1000000)
        self.check_refused_without_growth('/coactive_planner', '/coactive_planner/complete_trajectory',
                                          CompleteTrajectory, body)
        # The planner serves a well-formed request afterwards (and refuses its bad scene with its own status).
        answer = rospy.ServiceProxy('/coactive_planner/complete_trajectory', CompleteTrajectory)(
            scene=Scene(id='x'), num_waypoints=0)
        self.assertNotEqual(answer.status.code, Status.REQUEST_TOO_LARGE)


if __name__ == '__main__':
    rostest.rosrun('coactive_tests', 'oversized_requests', OversizedRequests, sys.argv)
