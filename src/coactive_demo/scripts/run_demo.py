#!/usr/bin/python3
"""make demo: runs launch/demo.launch with a fresh learner store and Rviz (record config) on an offscreen display for
the stills, shows the demo user's per-task progress, plots the learning curve and checks results/demo/.
Usage: run_demo.py REPO_ROOT [NAME:=VALUE ...] (demo.launch arguments)"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

PROGRESS = re.compile(r'task \d+/\d+ [^/\s]|  (feedback \d+ \(|looks further down \(|satisfied after |gave up after )')

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import coactive_record  # noqa: E402


def main(root, extra):
    out = os.path.join(root, 'results', 'demo')
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    store = tempfile.mkdtemp(prefix='coactive_demo_store_')
    xvfb = coactive_record.Xvfb(1280, 720)
    # One program, no shell (demo_user_node runs it with an argument vector).
    shot = 'ffmpeg -loglevel error -y -f x11grab -draw_mouse 0 -video_size %dx%d -i %s -frames:v 1 {file}' % (
        xvfb.width, xvfb.height, xvfb.display)
    env = xvfb.env()
    port = coactive_record.loopback_ros_env(env)
    command = ['roslaunch', '-p', str(port), os.path.join(root, 'launch', 'demo.launch'), 'rviz:=true',
               'store_dir:=' + store, 'results_dir:=' + out, 'screenshot_command:=' + shot] + extra
    log_path = os.path.join(tempfile.gettempdir(), 'coactive_demo_roslaunch_%d.log' % os.getpid())
    print('demo: ' + ' '.join(command[:4]) + ' ... (log: %s)' % log_path, flush=True)
    start = time.time()
    with open(log_path, 'w') as log:
        launch = subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=log, text=True)
        try:
            for line in launch.stdout:
                log.write(line)
                # The demo user's progress lines (task headers and indented feedback lines) go to the terminal. Each
                # is one write, but other nodes' log lines are written in pieces and may run into them.
                match = PROGRESS.search(line)
                if match:
                    print(line[match.start():], end='', flush=True)
            launch.wait()
        finally:
            coactive_record.stop(launch, grace=20.0)
            xvfb.stop()
            shutil.rmtree(store, ignore_errors=True)
    summary = os.path.join(out, 'summary.md')
    if not os.path.exists(summary):
        print('demo FAILED: no %s (see %s)' % (summary, log_path))
        return 1
    subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), 'plot_demo.py'), out],
                   check=True)
    with open(summary, 'a') as f:
        f.write('\n## Notes\n\n'
                '- One learner profile for all tasks, so the weights learned on a task carry over to the next '
                'tasks (their first rows start from them).\n'
                '- The default tasks are ones whose candidate sets (40 sampled trajectories) hold a trajectory this '
                'person accepts; in 2 of the 16 grocery tasks (g11, g12) no sampled candidate reaches label 4, '
                'so no re-rank feedback can satisfy the person there (results/eval/report.md).\n'
                '- The person sees three paths (the top and two lower ranks), so re-rank clicks are '
                'click-one-to-replace-top over the two lower ones; when neither looks better they push the wrist '
                '(zero-G): held over the stretch of the motion they dislike (guided through the better poses in '
                'order) or at one place, whichever looks better; when no push looks better either they ask to see other '
                'paths (the marker server\'s "show other paths": ranks 4-5, 6-7, 8-9 beside the top; '
                '`browse_before_correcting:=true` looks before pushing).\n'
                '- Planning for the learned preferences: after every feedback (and at the start of a task once the '
                'profile has learned) proposer_node improves the robot\'s best own candidate under the learned score '
                'w . phi (never a proposal, never one of the person\'s pushes, which are shown as the person made '
                'them); right after a push it refines that push instead (the push itself stays as made), with the '
                'waypoints it moved most held (ids ending in `_zero_g_1_p`). An improved one replaces the previous '
                'proposal (ids ending in `_p`) and everything is re-ranked. The person judges '
                'them by s*, which the learned score only approximates: a proposal can rank above a trajectory the '
                'person likes better.\n'
                '- The robot plays through executor_node and the FollowJointTrajectory action; the executor records '
                'the zero-G push as the correction.\n'
                '- Command: `make demo` (launch/demo.launch, fresh learner store, Rviz stills from an offscreen '
                'display).\n')
    print('demo: done in %.0f s; results in %s (summary.md, progress.csv, learning_curve.png, stills)' %
          (time.time() - start, out))
    return 0


if __name__ == '__main__':
    # Further arguments are demo.launch arguments (NAME:=VALUE), e.g. browse_before_correcting:=true.
    sys.exit(main(os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else '.'), sys.argv[2:]))
