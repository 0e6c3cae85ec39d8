#!/usr/bin/python3
"""No one off the machine gets in: with the loopback default (ROS_IP=127.0.0.1), every TCP port that any process of
the grocery setup listens on — roslaunch, its master and rosout, planner_node, learner_node, the marker server, the
simulated Baxter, robot_state_publisher — refuses a connection made through the machine's non-loopback address.

Phase 1 runs the setup the documented way (coactive_ros's loopback_only in front of roslaunch, as make demo does) and
probes every process of the launch. Phase 2 runs plain roslaunch and probes the stack's own nodes and
robot_state_publisher (linked-in and launch-prefix protection); ROS's own rosout is exposed there, as the README says.
Needs a non-loopback IPv4 address: the machine's, or (as root) a dummy interface the test adds and removes.

Usage: network_exposure_test.py --repo DIR [--gtest_output=xml:RESULT.xml]
"""
import argparse
import errno
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest
import xmlrpc.client

import rosunit

REPO = None
PROBE_INTERFACE = 'coactive-probe'
PROBE_ADDRESS = '198.51.100.7'
# Executable names of the processes that must refuse in each phase (the stack's nodes and robot_state_publisher).
OWN_NODES = {'planner_node', 'learner_node', 'marker_server_node', 'baxter_sim_node', 'executor_node',
             'robot_state_publisher'}
ROS_CORE = {'rosmaster', 'rosout', 'roslaunch'}
SERVICES = ['/coactive_planner/sample_trajectories', '/coactive_learner/rank',
            '/coactive_executor/execute_trajectory']


def global_ipv4_addresses():
    out = subprocess.run(['ip', '-4', '-o', 'addr', 'show', 'scope', 'global'], capture_output=True,
                         text=True).stdout
    return [m.group(1) for m in re.finditer(r'inet (\d+\.\d+\.\d+\.\d+)/', out)]


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


def listening_sockets():
    """{socket inode: (local address, port)} of every listening TCP socket (IPv4 and IPv6)."""
    sockets = {}
    for table, width in (('/proc/net/tcp', 8), ('/proc/net/tcp6', 32)):
        try:
            with open(table) as f:
                lines = f.readlines()[1:]
        except OSError:
            continue
        for line in lines:
            fields = line.split()
            if len(fields) < 10 or fields[3] != '0A':
                continue
            address, port = fields[1].split(':')
            if width == 8:
                host = socket.inet_ntoa(bytes.fromhex(address)[::-1])
            else:
                raw = bytes.fromhex(address)
                host = socket.inet_ntop(socket.AF_INET6, b''.join(raw[i:i + 4][::-1] for i in range(0, 16, 4)))
            sockets[int(fields[9])] = (host, int(port, 16))
    return sockets


def process_tree(root):
    """pids of `root` and all its descendants."""
    children = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            with open('/proc/%s/stat' % entry) as f:
                stat = f.read()
        except OSError:
            continue
        parent = int(stat.rsplit(')', 1)[1].split()[1])
        children.setdefault(parent, []).append(int(entry))
    tree, todo = [], [root]
    while todo:
        pid = todo.pop()
        tree.append(pid)
        todo.extend(children.get(pid, []))
    return tree


def process_name(pid):
    """The executable (or, for Python programs, the script) a process runs."""
    try:
        with open('/proc/%d/cmdline' % pid, 'rb') as f:
            argv = [a.decode(errors='replace') for a in f.read().split(b'\0') if a]
    except OSError:
        return '?'
    if not argv:
        return '?'
    if os.path.basename(argv[0]).startswith('python') and len(argv) > 1:
        return os.path.basename(argv[1])
    return os.path.basename(argv[0])


def sockets_of(pid, listening):
    found = []
    try:
        for fd in os.listdir('/proc/%d/fd' % pid):
            try:
                target = os.readlink('/proc/%d/fd/%s' % (pid, fd))
            except OSError:
                continue
            match = re.match(r'socket:\[(\d+)\]', target)
            if match and int(match.group(1)) in listening:
                found.append(listening[int(match.group(1))])
    except OSError:
        pass
    return found


def refused(address, port):
    """True when a TCP connection to address:port is refused (what a loopback-only socket does)."""
    with socket.socket() as s:
        s.settimeout(3.0)
        try:
            s.connect((address, port))
            return False
        except ConnectionRefusedError:
            return True
        except OSError as error:
            return error.errno in (errno.ECONNREFUSED, errno.EHOSTUNREACH)


class LaunchedSetup(object):
    """The grocery setup (launch/grocery_baxter.launch, no Rviz) on a private master, until stop()."""

    def __init__(self, wrapped):
        self.port = free_port()
        env = dict(os.environ)
        env['ROS_MASTER_URI'] = 'http://127.0.0.1:%d' % self.port
        env['ROS_IP'] = '127.0.0.1'
        env.pop('ROS_HOSTNAME', None)
        env.pop('LD_PRELOAD', None)
        self.store = tempfile.mkdtemp(prefix='coactive_exposure_store_')
        command = ['roslaunch', '-p', str(self.port), os.path.join(REPO, 'launch', 'grocery_baxter.launch'),
                   'rviz:=false', 'store_dir:=' + self.store, 'num_candidates:=10']
        if wrapped:
            command = [os.path.join(REPO, 'src', 'coactive_ros', 'scripts', 'loopback_only')] + command
        self.log = open(os.path.join(self.store, 'roslaunch.log'), 'w')
        self.process = subprocess.Popen(command, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                        start_new_session=True)
        self.master = xmlrpc.client.ServerProxy(env['ROS_MASTER_URI'])

    def wait_until_up(self, timeout=240.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError('roslaunch exited with %s (log %s)' % (self.process.returncode, self.log.name))
            try:
                code, _, state = self.master.getSystemState('/network_exposure_test')
                services = set(name for name, _ in state[2]) if code == 1 else set()
                publishers = set(name for name, _ in state[0]) if code == 1 else set()
                if all(s in services for s in SERVICES) and '/coactive_markers/display_state' in publishers:
                    self.wait_listeners_stable(deadline)
                    return
            except (OSError, xmlrpc.client.Error):
                pass
            time.sleep(0.5)
        raise RuntimeError('the setup did not come up within %.0f s (log %s)' % (timeout, self.log.name))

    def wait_listeners_stable(self, deadline):
        """Until two looks 0.5 s apart find the same listening sockets (nodes open theirs while they start)."""
        previous = None
        while time.time() < deadline:
            current = sorted(self.listeners())
            if current == previous:
                return
            previous = current
            time.sleep(0.5)
        raise RuntimeError('the listening sockets kept changing (log %s)' % self.log.name)

    def listeners(self):
        """[(pid, name, local address, port)] for every listening socket of the launch's processes."""
        listening = listening_sockets()
        return [(pid, process_name(pid), host, port) for pid in process_tree(self.process.pid)
                for host, port in sockets_of(pid, listening)]

    def stop(self):
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.log.close()
        subprocess.run(['rm', '-rf', self.store])


class NetworkExposureTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.added_interface = False
        addresses = global_ipv4_addresses()
        if not addresses and os.geteuid() == 0:
            subprocess.run(['ip', 'link', 'add', PROBE_INTERFACE, 'type', 'dummy'], check=True)
            subprocess.run(['ip', 'addr', 'add', PROBE_ADDRESS + '/32', 'dev', PROBE_INTERFACE], check=True)
            subprocess.run(['ip', 'link', 'set', PROBE_INTERFACE, 'up'], check=True)
            cls.added_interface = True
            addresses = [PROBE_ADDRESS]
        if not addresses:
            raise RuntimeError('no non-loopback IPv4 address to probe from, and not root to add one')
        cls.address = addresses[0]

    @classmethod
    def tearDownClass(cls):
        if cls.added_interface:
            subprocess.run(['ip', 'link', 'del', PROBE_INTERFACE])

    def probe(self, wrapped, must_refuse):
        setup = LaunchedSetup(wrapped)
        try:
            setup.wait_until_up()
            listeners = setup.listeners()
            seen = set(name for _, name, _, _ in listeners)
            missing = sorted(must_refuse - seen)
            self.assertFalse(missing, 'no listening socket found for %s (found %s)' % (missing, sorted(seen)))
            accepted = ['%s (pid %d) port %d bound to %s' % (name, pid, port, host)
                        for pid, name, host, port in listeners
                        if name in must_refuse and not refused(self.address, port)]
            self.assertFalse(accepted, 'reachable through %s: %s' % (self.address, '; '.join(accepted)))
            for pid, name, host, port in listeners:
                if name in must_refuse:
                    print('refused through %s: %s (pid %d) port %d, bound to %s' % (self.address, name, pid, port,
                                                                                   host))
            return listeners
        finally:
            setup.stop()

    def test_documented_launch_exposes_no_port(self):
        self.probe(True, OWN_NODES | ROS_CORE)

    def test_plain_roslaunch_keeps_the_stacks_nodes_private(self):
        self.probe(False, OWN_NODES | {'rosmaster', 'roslaunch'})


def main():
    global REPO
    parser = argparse.ArgumentParser()
    parser.add_argument('--repo', required=True)
    args, rest = parser.parse_known_args()
    REPO = os.path.realpath(args.repo)
    rosunit.unitrun('coactive_tests', 'network_exposure', NetworkExposureTest, sysargs=[sys.argv[0]] + rest)


if __name__ == '__main__':
    main()
