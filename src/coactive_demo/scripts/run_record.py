#!/usr/bin/python3
"""make record: films a trajectory before and after learning, like the paper's Figs. 10 and 11. Rviz (record config)
runs on an offscreen display; the simulated Baxter plays the top trajectory of one grocery task while ffmpeg records
it and stills are taken at its start, middle and end; then a simulated person (demo_user_node) trains the robot on
that task until satisfied, and the learned top trajectory is filmed the same way. Writes results/record/.
Usage: run_record.py REPO_ROOT"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import coactive_record  # noqa: E402


class Recorder(object):
    def __init__(self, xvfb, out):
        import rospy
        from coactive_msgs.msg import DisplayState, ExecutionState
        from visualization_msgs.msg import InteractiveMarkerFeedback
        self.rospy, self.State, self.Feedback = rospy, ExecutionState, InteractiveMarkerFeedback
        self.xvfb, self.out = xvfb, out
        rospy.init_node('recorder', disable_signals=True)
        self.display = self.robot = None
        rospy.Subscriber('/coactive_markers/display_state', DisplayState, self._on_display, queue_size=5)
        rospy.Subscriber('/coactive_executor/state', ExecutionState, self._on_robot, queue_size=100)
        self.feedback = rospy.Publisher('/coactive_markers/feedback', InteractiveMarkerFeedback, queue_size=10)

    def _on_display(self, msg):
        self.display = msg

    def _on_robot(self, msg):
        self.robot = msg

    def wait(self, predicate, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if predicate():
                return
            time.sleep(0.01)
        raise RuntimeError('timed out waiting for ' + what)

    def film(self, name):
        """Plays the top trajectory on the robot, filming it; stills at 0, 50 and 100 % of its duration."""
        self.wait(lambda: self.display is not None and len(self.display.top) == 3, 300, 'three shown paths')
        self.wait(lambda: self.robot is not None and self.robot.state != self.State.HELD, 60, 'the robot')
        coactive_record.wait_for_paths(self.xvfb, os.path.join(self.out, name + '_paths.png'), 100, 120)
        top = self.display.top[0].id
        before = self.display.robot_execution_id
        video = coactive_record.start_video(self.xvfb, os.path.join(self.out, name + '.mp4'))
        time.sleep(1.0)
        f = self.Feedback()
        f.header.frame_id = self.display.scene.header.frame_id
        f.client_id = '/recorder/InteractiveMarkers'
        f.marker_name, f.control_name, f.event_type, f.menu_entry_id = 'path_rank_1', 'menu', f.MENU_SELECT, 5
        f.pose.orientation.w = 1.0
        self.feedback.publish(f)
        self.wait(lambda: self.display.robot_execution_id != before, 60, 'the robot to start ' + top)
        execution = self.display.robot_execution_id
        for label, fraction in (('start', 0.0), ('middle', 0.5), ('end', 1.0)):
            self.wait(lambda: self.robot.execution_id == execution and
                      (self.robot.progress >= fraction or self.robot.state == self.State.FINISHED), 120,
                      '%s of %s' % (label, top))
            coactive_record.screenshot(self.xvfb, os.path.join(self.out, '%s_%s.png' % (name, label)))
        time.sleep(1.0)
        coactive_record.stop_video(video)
        return top


def main(root):
    out = os.path.join(root, 'results', 'record')
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    store = tempfile.mkdtemp(prefix='coactive_record_store_')
    xvfb = coactive_record.Xvfb(1280, 720)
    env = xvfb.env()
    port = coactive_record.loopback_ros_env(env)
    os.environ.update({'ROS_MASTER_URI': env['ROS_MASTER_URI'], 'ROS_IP': '127.0.0.1'})
    log_path = os.path.join(tempfile.gettempdir(), 'coactive_record_roslaunch_%d.log' % os.getpid())
    print('record: roslaunch log in ' + log_path, flush=True)
    log = open(log_path, 'w')
    launch = subprocess.Popen(['roslaunch', '-p', str(port), os.path.join(root, 'launch', 'record.launch'),
                               'store_dir:=' + store], env=env, stdout=log, stderr=subprocess.STDOUT)
    user = None
    try:
        time.sleep(3.0)
        recorder = Recorder(xvfb, out)
        before = recorder.film('before')
        print('record: filmed the untrained top trajectory ' + before, flush=True)
        user = subprocess.Popen(['rosrun', 'coactive_demo', 'demo_user_node', '__name:=demo_user',
                                 '_profile:=careful', '_max_feedbacks:=8', '_robot_namespace:=coactive_executor',
                                 '_hand_namespace:=baxter_sim',
                                 '_base_link:=base', '_tip_link:=right_gripper',
                                 '_results_dir:=' + os.path.join(out, 'training'),
                                 '_title:=make record: training on the filmed task'], env=env)
        if user.wait(timeout=900) != 0:
            raise RuntimeError('the simulated person failed (see %s)' % log_path)
        feedbacks = recorder.display.feedback_count
        after = recorder.film('after')
        print('record: filmed the learned top trajectory %s after %d feedbacks' % (after, feedbacks), flush=True)
        with open(os.path.join(out, 'README.md'), 'w') as readme:
            readme.write(
                '# make record: a trajectory before and after learning\n\n'
                'Task `%s` on the simulated Baxter, Rviz offscreen (Xvfb, Mesa software GL, `rviz/record.rviz`).\n'
                'Red, green, blue: the top three trajectories (paths of the held object).\n\n'
                '- before learning (weights zero): top `%s`; `before.mp4`, `before_start.png`, `before_middle.png`, '
                '`before_end.png`, `before_paths.png`\n'
                '- after %d feedbacks from the simulated person (profile `careful`, see `training/summary.md`): top '
                '`%s`; `after.mp4`, `after_start.png`, `after_middle.png`, `after_end.png`, `after_paths.png`\n'
                % (recorder.display.scene.id, before, feedbacks, after))
    finally:
        coactive_record.stop(user)
        coactive_record.stop(launch, grace=20.0)
        xvfb.stop()
        shutil.rmtree(store, ignore_errors=True)
    print('record: results in ' + out)
    return 0


if __name__ == '__main__':
    sys.exit(main(os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else '.')))
