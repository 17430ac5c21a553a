"""Helpers of the go2_control rostests: plans as nav_msgs/Path, waits on conditions."""
import math
import threading
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path


def make_path(points, stamp, frame="map", spacing=0.1):
    """A Path through `points` (x, y), resampled every `spacing` m, headings along it."""
    dense = [points[0]]
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        n = max(1, int(math.ceil(math.hypot(x1 - x0, y1 - y0) / spacing)))
        dense += [(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n) for i in range(1, n + 1)]
    path = Path()
    path.header.stamp = stamp
    path.header.frame_id = frame
    for i, (x, y) in enumerate(dense):
        nx, ny = dense[min(i + 1, len(dense) - 1)]
        px, py = dense[max(i - 1, 0)]
        yaw = math.atan2(ny - py, nx - px)
        ps = PoseStamped()
        ps.header = path.header
        ps.pose.position.x, ps.pose.position.y = x, y
        ps.pose.orientation.z, ps.pose.orientation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        path.poses.append(ps)
    return path


def arc(cx, cy, r, a0, a1, n=8):
    return [(cx + r * math.cos(a0 + (a1 - a0) * i / n), cy + r * math.sin(a0 + (a1 - a0) * i / n))
            for i in range(n + 1)]


class Latest:
    """Keeps the messages of a topic; wait(pred, timeout) blocks until pred(msgs) holds."""

    def __init__(self, topic, cls, tcp_nodelay=True):
        self.msgs = []
        self.cond = threading.Condition()
        self.sub = rospy.Subscriber(topic, cls, self.cb, queue_size=1000, tcp_nodelay=tcp_nodelay)

    def cb(self, msg):
        with self.cond:
            self.msgs.append(msg)
            self.cond.notify_all()

    def wait(self, pred, timeout_s):
        """Wall-clock timeout; True when pred(list of messages) became true."""
        end = time.monotonic() + timeout_s
        with self.cond:
            while not pred(self.msgs):
                left = end - time.monotonic()
                if left <= 0 or rospy.is_shutdown():
                    return False
                self.cond.wait(min(left, 0.5))
            return True


def wait_for_connections(pub, timeout_s=30.0):
    """Polls the publisher's connections (wall clock), as the lockstep protocol asks."""
    end = time.monotonic() + timeout_s
    while pub.get_num_connections() == 0:
        if time.monotonic() > end or rospy.is_shutdown():
            return False
        time.sleep(0.01)
    return True
