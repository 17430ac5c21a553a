#!/usr/bin/python3
"""rostest victims_lockstep.test: two lockstep sims with a victim node each, driven by the
same scripted controller (walk towards the victim). The sims only advance if the victim
node acks every camera frame; tracks are published for every acked frame (same stamp,
before the ack) and are identical in both runs; the victim gets confirmed."""
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import TwistStamped
from go2_msgs.msg import Victim, VictimArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo
from go2_msgs.msg import LockstepAck

STEPS = 200  # 4 s of sim time at 0.02 s per step
STEP_NS = 20000000
WALL_TIMEOUT_S = 90.0


class Run:
    """The scripted controller of one namespace plus recorders of frames, acks, tracks."""

    def __init__(self, ns):
        self.ns = ns + "/"
        self.lock = threading.Lock()
        self.odoms = 0
        self.last_odom_stamp = None
        self.frames, self.acks, self.tracks = [], [], []
        self.done = threading.Event()
        self.cmd_pub = rospy.Publisher(self.ns + "sim/lockstep_cmd_vel", TwistStamped,
                                       queue_size=10, tcp_nodelay=True)
        rospy.Subscriber(self.ns + "camera/color/camera_info", CameraInfo, self.on_info,
                         queue_size=100, tcp_nodelay=True)
        rospy.Subscriber(self.ns + "sim/lockstep_ack", LockstepAck, self.on_ack, queue_size=100,
                         tcp_nodelay=True)
        rospy.Subscriber(self.ns + "victims/tracks", VictimArray, self.on_tracks,
                         queue_size=100, tcp_nodelay=True)
        deadline = rospy.get_time() + 40.0
        while self.cmd_pub.get_num_connections() == 0:  # protocol rule 4
            if rospy.get_time() > deadline:
                raise RuntimeError(self.ns + ": the sim did not subscribe to our commands")
            rospy.sleep(0.05)
        rospy.Subscriber(self.ns + "odom", Odometry, self.on_odom, queue_size=100,
                         tcp_nodelay=True)

    def on_info(self, msg):
        with self.lock:
            self.frames.append(msg.header.stamp.to_nsec())

    def on_ack(self, msg):
        if msg.header.frame_id == "victims":
            with self.lock:
                self.acks.append(msg.header.stamp.to_nsec())

    def on_tracks(self, msg):
        content = tuple((v.id, v.state, v.position.x, v.position.y, v.position.z, v.confidence,
                         v.observation_count, v.first_seen.to_nsec(), v.confirmed_stamp.to_nsec())
                        for v in msg.victims)
        with self.lock:
            self.tracks.append((msg.header.stamp.to_nsec(), content))

    def on_odom(self, msg):
        with self.lock:
            # rospy can deliver a latched message again over a doubled connection (seen in CI,
            # also out of order: an older stamp after a newer one). Counting deliveries
            # stopped one run a step early, so one frame fewer than the other run (39 vs 38,
            # twice). The step is the stamp's, and each stamp is answered once, in order.
            stamp = msg.header.stamp.to_nsec()
            if self.last_odom_stamp is not None and stamp <= self.last_odom_stamp:
                return
            self.last_odom_stamp = stamp
            step = int(round(stamp / float(STEP_NS)))
            self.odoms += 1
        if step >= STEPS - 1:
            self.done.set()
            return
        cmd = TwistStamped()
        cmd.header.stamp = msg.header.stamp
        cmd.header.frame_id = "controller"
        cmd.twist.linear.x = 0.3 if step >= 10 else 0.0  # stand, then walk towards the victim
        self.cmd_pub.publish(cmd)


class VictimsLockstepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_victims_lockstep")

    def test_acks_and_identical_tracks(self):
        runs = [Run("run_a"), Run("run_b")]
        for r in runs:
            self.assertTrue(r.done.wait(WALL_TIMEOUT_S),
                            "%s: stalled after %d steps (%d frames, %d acks)" % (
                                r.ns, r.odoms, len(r.frames), len(r.acks)))
        # Let the last acks and tracks arrive (messages, not a condition on time).
        deadline = rospy.get_time() + 10.0
        while rospy.get_time() < deadline and any(
                len(r.tracks) < len(r.acks) or len(r.acks) < len(r.frames) for r in runs):
            rospy.sleep(0.05)
        for r in runs:
            with r.lock:
                frames, acks, tracks = list(r.frames), list(r.acks), list(r.tracks)
            # 10 Hz camera, frames 0.1, 0.2, ... (none at 0) until the controller stopped (~3.9 s)
            self.assertGreaterEqual(len(frames), 35, r.ns)
            self.assertEqual(frames[:35], [(k + 1) * 100000000 for k in range(35)], r.ns)
            self.assertEqual(acks, frames, r.ns + ": every frame acked, in order")
            self.assertEqual([t[0] for t in tracks], acks, r.ns + ": tracks for every acked frame")
        a, b = runs[0].tracks, runs[1].tracks
        self.assertEqual(len(a), len(b))
        for k, (ta, tb) in enumerate(zip(a, b)):
            self.assertEqual(ta, tb, "tracks differ at frame %d" % k)
        states = [v[1] for v in a[-1][1]]
        self.assertIn(Victim.CONFIRMED, states, str(a[-1]))


if __name__ == "__main__":
    rostest.rosrun("go2_victims", "victims_lockstep", VictimsLockstepTest)
