#!/usr/bin/python3
"""Offscreen Rviz for coactive: an Xvfb display, Rviz on it with Mesa's software GL, screenshots (xwd | convert),
MP4 recordings (ffmpeg x11grab) and counting the red, green and blue path pixels of a screenshot.

Used by make record, make demo (stills) and the Rviz render rostest. Every process it starts is ended by its pid."""
import os
import signal
import socket
import subprocess
import time

# A path pixel: one channel saturated, the other two (almost) zero. Rviz draws line strips unlit, so the paths keep
# their exact colours, while lit surfaces (Baxter's red arm, shaded spheres) always mix in the other channels.
PATH_PIXEL = {'red': (0, 1, 2), 'green': (1, 0, 2), 'blue': (2, 0, 1)}


PRELOAD = 'libcoactive_loopback_preload.so'


def loopback_preload(env):
    """coactive_ros's loopback-only bind() library, found on the sourced workspace's LD_LIBRARY_PATH."""
    for directory in env.get('LD_LIBRARY_PATH', '').split(':'):
        path = os.path.join(directory, PRELOAD)
        if directory and os.path.isfile(path):
            return path
    raise RuntimeError(PRELOAD + ' is not on LD_LIBRARY_PATH: source catkin_ws/devel/setup.bash')


def loopback_ros_env(env):
    """A free port on 127.0.0.1 for a private roscore and `env` pointed at it, loopback only: every process started
    with it (roslaunch, its master and rosout, every node, Rviz) advertises 127.0.0.1 and binds its sockets there
    (README, "Network exposure"). Returns the port."""
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        port = s.getsockname()[1]
    env['ROS_MASTER_URI'] = 'http://127.0.0.1:%d' % port
    env['ROS_IP'] = '127.0.0.1'
    env.pop('ROS_HOSTNAME', None)
    preload = loopback_preload(env)
    env['LD_PRELOAD'] = preload + (':' + env['LD_PRELOAD'] if env.get('LD_PRELOAD') else '')
    return port


class Xvfb(object):
    """An X server on a free display number (Xvfb -displayfd)."""

    def __init__(self, width=1280, height=720):
        self.width, self.height = width, height
        read_fd, write_fd = os.pipe()
        self.process = subprocess.Popen(
            ['Xvfb', '-displayfd', str(write_fd), '-screen', '0', '%dx%dx24' % (width, height), '-nolisten', 'tcp',
             '+extension', 'GLX'], pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        with os.fdopen(read_fd) as pipe:
            number = pipe.readline().strip()
        if not number:
            self.stop()
            raise RuntimeError('Xvfb did not report a display number')
        self.display = ':' + number

    def env(self):
        env = dict(os.environ)
        env['DISPLAY'] = self.display
        env['LIBGL_ALWAYS_SOFTWARE'] = '1'
        env.setdefault('LP_NUM_THREADS', '1')
        env['XDG_RUNTIME_DIR'] = env.get('XDG_RUNTIME_DIR', '/tmp/runtime-%d' % os.getuid())
        os.makedirs(env['XDG_RUNTIME_DIR'], mode=0o700, exist_ok=True)
        return env

    def stop(self):
        stop(self.process)


def stop(process, grace=5.0):
    """Ends a process this module started (SIGINT, then SIGKILL), by its pid only."""
    if process is None or process.poll() is not None:
        return
    process.send_signal(signal.SIGINT)
    try:
        process.wait(grace)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()


def start_rviz(xvfb, config, fixed_frame, log_path=None):
    """Rviz full-screen on the Xvfb display with `config` and the given fixed frame."""
    log = open(log_path, 'w') if log_path else subprocess.DEVNULL
    return subprocess.Popen(['rviz', '-d', config, '-f', fixed_frame, '--fullscreen', '__name:=rviz_offscreen'],
                            env=xvfb.env(), stdout=log, stderr=subprocess.STDOUT)


def screenshot(xvfb, path):
    """The whole Xvfb screen as a PNG."""
    xwd = subprocess.Popen(['xwd', '-root', '-silent', '-display', xvfb.display], stdout=subprocess.PIPE)
    subprocess.run(['/usr/bin/convert', 'xwd:-', 'png:' + path], stdin=xwd.stdout, check=True)
    xwd.stdout.close()
    if xwd.wait() != 0:
        raise RuntimeError('xwd failed on ' + xvfb.display)
    return path


def start_video(xvfb, path, fps=15):
    """Starts recording the screen to an H.264 MP4; stop_video() finishes the file."""
    return subprocess.Popen(
        ['ffmpeg', '-loglevel', 'error', '-y', '-f', 'x11grab', '-draw_mouse', '0', '-framerate', str(fps), '-video_size',
         '%dx%d' % (xvfb.width, xvfb.height), '-i', xvfb.display, '-c:v', 'libx264', '-preset', 'ultrafast',
         '-pix_fmt', 'yuv420p', path], stdin=subprocess.PIPE, stdout=subprocess.DEVNULL)


def stop_video(process):
    if process.poll() is None:
        process.communicate(b'q', timeout=30)


def count_path_pixels(path, bright=200, dark=20):
    """{'red': n, 'green': n, 'blue': n}: pixels whose channel is >= bright while the other two are <= dark."""
    from PIL import Image
    image = Image.open(path).convert('RGB')
    counts = {name: 0 for name in PATH_PIXEL}
    for pixel in image.getdata():
        for name, (main, a, b) in PATH_PIXEL.items():
            if pixel[main] >= bright and pixel[a] <= dark and pixel[b] <= dark:
                counts[name] += 1
    return counts


def wait_for_paths(xvfb, path, minimum, timeout, interval=2.0):
    """Screenshots every `interval` s until each path colour has `minimum` pixels; returns the last counts."""
    deadline = time.time() + timeout
    counts = {}
    while time.time() < deadline:
        time.sleep(interval)
        screenshot(xvfb, path)
        counts = count_path_pixels(path)
        if all(n >= minimum for n in counts.values()):
            break
    return counts
