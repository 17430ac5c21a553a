#!/usr/bin/python3
"""rostest victims_bad_input.test: synthetic colour/depth/camera_info frames, good and bad
(wrong encoding, size mismatch, NaN depth, unknown frame (no tf), zero intrinsics, no
camera_info, out of order): each bad one is counted on victims/stats under its reason, the
node publishes victims/tracks for every complete frame and goes on with good frames."""
import struct
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from diagnostic_msgs.msg import DiagnosticStatus
from go2_msgs.msg import VictimArray
from sensor_msgs.msg import CameraInfo, Image

W, H = 32, 24


def frame(stamp, encoding="rgb8", depth_value=2.0, depth_size=(W, H), frame_id="camera_optical_frame", fx=16.0):
    t = rospy.Time.from_sec(stamp)
    rgb = Image(width=W, height=H, encoding=encoding, step=3 * W, data=bytes([120, 120, 120]) * (W * H))
    rgb.header.stamp, rgb.header.frame_id = t, frame_id
    dw, dh = depth_size
    depth = Image(width=dw, height=dh, encoding="32FC1", step=4 * dw,
                  data=struct.pack("<%df" % (dw * dh), *([depth_value] * (dw * dh))))
    depth.header.stamp, depth.header.frame_id = t, frame_id
    info = CameraInfo(width=W, height=H)
    info.K = [fx, 0, (W - 1) / 2.0, 0, fx, (H - 1) / 2.0, 0, 0, 1]
    info.header.stamp, info.header.frame_id = t, frame_id
    return rgb, depth, info


class BadInputTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_victims_bad_input")

    def setUp(self):
        # map -> camera_optical_frame: the camera 0.4 m up looking along map x.
        self.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id, t.child_frame_id = "map", "camera_optical_frame"
        t.transform.translation.z = 0.4
        t.transform.rotation.x, t.transform.rotation.y = -0.5, 0.5
        t.transform.rotation.z, t.transform.rotation.w = -0.5, 0.5
        self.tf.sendTransform(t)
        self.lock = threading.Lock()
        self.stats = {}
        self.track_stamps = []
        self.changed = threading.Condition(self.lock)
        rospy.Subscriber("victims/stats", DiagnosticStatus, self.on_stats, queue_size=50)
        rospy.Subscriber("victims/tracks", VictimArray, self.on_tracks, queue_size=50)
        self.pubs = [rospy.Publisher("camera/color/image_raw", Image, queue_size=50),
                     rospy.Publisher("camera/depth/image_raw", Image, queue_size=50),
                     rospy.Publisher("camera/color/camera_info", CameraInfo, queue_size=50)]
        deadline = rospy.get_time() + 20.0
        while any(p.get_num_connections() == 0 for p in self.pubs):
            self.assertLess(rospy.get_time(), deadline, "the victim node did not subscribe")
            rospy.sleep(0.05)

    def on_stats(self, msg):
        with self.lock:
            self.stats = {kv.key: int(kv.value) for kv in msg.values}
            self.changed.notify_all()

    def on_tracks(self, msg):
        with self.lock:
            self.track_stamps.append(round(msg.header.stamp.to_sec(), 3))
            self.changed.notify_all()

    def send(self, msgs, with_info=True):
        rgb, depth, info = msgs
        self.pubs[0].publish(rgb)
        self.pubs[1].publish(depth)
        if with_info:
            self.pubs[2].publish(info)

    def wait_for(self, key, value, timeout=10.0):
        with self.lock:
            ok = self.changed.wait_for(lambda: self.stats.get(key, 0) >= value, timeout)
            self.assertTrue(ok, "%s never reached %d: %s" % (key, value, self.stats))

    def test_bad_frames_are_counted_and_skipped(self):
        # Good frames until one is processed (the static transform may arrive late).
        t = 1.0
        deadline = rospy.get_time() + 20.0
        while self.stats.get("frames_processed", 0) < 1:
            self.assertLess(rospy.get_time(), deadline, str(self.stats))
            self.send(frame(t))
            t += 0.1
            rospy.sleep(0.1)
        cases = [("skipped_bad_encoding", frame(t + 0.1, encoding="bgr8")),
                 ("skipped_bad_size", frame(t + 0.2, depth_size=(W // 2, H // 2))),
                 ("skipped_nan_depth", frame(t + 0.3, depth_value=float("nan"))),
                 ("skipped_missing_tf", frame(t + 0.4, frame_id="nowhere")),
                 ("skipped_bad_intrinsics", frame(t + 0.5, fx=0.0))]
        for key, msgs in cases:
            before = self.stats.get(key, 0)
            self.send(msgs)
            self.wait_for(key, before + 1)
            stamp = round(msgs[0].header.stamp.to_sec(), 3)
            with self.lock:  # tracks were still published for the skipped frame
                self.assertTrue(self.changed.wait_for(lambda: stamp in self.track_stamps, 10.0),
                                "%s: no tracks stamped %.3f: %s" % (key, stamp, self.track_stamps))
        # An image pair whose camera_info never comes: dropped once the queue moves on.
        self.send(frame(t + 0.6), with_info=False)
        for k in range(12):
            self.send(frame(t + 0.7 + 0.1 * k))
            rospy.sleep(0.02)
        self.wait_for("skipped_no_camera_info", 1)
        # Older than the last processed frame: never processed (the synchroniser drops it),
        # and the node goes on with good frames; tracks stay in stamp order.
        processed = self.stats["frames_processed"]
        self.send(frame(t + 0.65))
        self.send(frame(t + 2.0))
        self.wait_for("frames_processed", processed + 1)
        with self.lock:
            stamps = list(self.track_stamps)
        self.assertNotIn(round(t + 0.65, 3), stamps)
        self.assertEqual(stamps, sorted(set(stamps)))
        self.assertGreaterEqual(self.stats["frames_skipped"], 6)


if __name__ == "__main__":
    rostest.rosrun("go2_victims", "victims_bad_input", BadInputTest)
