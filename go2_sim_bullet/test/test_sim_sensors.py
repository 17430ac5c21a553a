#!/usr/bin/python3
"""rostest: the real sim node publishes points (x,y,z,intensity,ring; lidar_link; 16 rings),
the RGB-D camera in camera_optical_frame and imu, and tf reaches both sensor frames."""
import threading
import unittest

import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import CameraInfo, Image, Imu, PointCloud2, PointField
from sensor_msgs import point_cloud2


class First:
    """The first message of a topic."""

    def __init__(self, topic, cls):
        self.msg = None
        self.event = threading.Event()
        self.sub = rospy.Subscriber(topic, cls, self.cb, queue_size=2)

    def cb(self, msg):
        if self.msg is None:
            self.msg = msg
            self.event.set()

    def wait(self, timeout=30.0):
        assert self.event.wait(timeout), "no message on %s" % self.sub.name
        return self.msg


class SimSensorsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_sensors")

    def test_sensors(self):
        points = First("points", PointCloud2)
        color = First("camera/color/image_raw", Image)
        depth = First("camera/depth/image_raw", Image)
        info = First("camera/color/camera_info", CameraInfo)
        imu = First("imu", Imu)
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)

        cloud = points.wait()
        self.assertEqual(cloud.header.frame_id, "lidar_link")
        fields = {f.name: (f.offset, f.datatype) for f in cloud.fields}
        self.assertEqual(fields["x"], (0, PointField.FLOAT32))
        self.assertEqual(fields["y"], (4, PointField.FLOAT32))
        self.assertEqual(fields["z"], (8, PointField.FLOAT32))
        self.assertEqual(fields["intensity"], (12, PointField.FLOAT32))
        self.assertEqual(fields["ring"], (16, PointField.UINT16))
        rings = set()
        hits = 0
        for x, y, z, intensity, ring in point_cloud2.read_points(
                cloud, field_names=("x", "y", "z", "intensity", "ring")):
            rings.add(ring)
            hits += intensity > 0.0
        self.assertEqual(rings, set(range(16)))
        self.assertEqual(cloud.width * cloud.height, 16 * 360)
        self.assertGreater(hits, 100)  # S1 has walls within 12 m

        for img, enc in ((color.wait(), "rgb8"), (depth.wait(), "32FC1")):
            self.assertEqual(img.header.frame_id, "camera_optical_frame")
            self.assertEqual(img.encoding, enc)
            self.assertEqual((img.width, img.height), (320, 240))
        self.assertEqual(info.wait().header.frame_id, "camera_optical_frame")
        self.assertEqual(imu.wait().header.frame_id, "imu_link")
        self.assertGreater(cloud.header.stamp.to_sec(), 0.0 - 1e-9)

        # tf: odom -> base (sim) and base -> sensor frames (robot_state_publisher).
        for frame in ("lidar_link", "camera_optical_frame", "imu_link"):
            t = buf.lookup_transform("map", frame, rospy.Time(0), rospy.Duration(20.0))
            self.assertEqual(t.child_frame_id, frame)


if __name__ == "__main__":
    rostest.rosrun("go2_sim_bullet", "sim_sensors", SimSensorsTest)
