#!/usr/bin/python3
"""rostest of octomap_server (node or nodelet): a synthetic box-room cloud
gives a latched projected_map in `map` with the configured resolution; a
depth frame is counted in coverage_map; a cloud full of NaNs leaves the map
unchanged and is counted on ~stats; a cloud in an unknown frame is dropped and
counted; ~save_map writes a .bt; ~reset clears the maps."""
import math
import os
import struct
import subprocess
import tempfile
import threading
import unittest

import roslib.packages
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticStatus
from go2_msgs.srv import SaveMap
from nav_msgs.msg import OccupancyGrid
from sensor_msgs import point_cloud2
from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField
from std_msgs.msg import Header
from std_srvs.srv import Empty

SENSOR = (3.0, 2.0, 0.45)  # static tf map -> lidar_link (launch file)
ROOM = (6.0, 4.0, 2.0)     # room [0, 6] x [0, 4], walls 2 m high, floor z = 0


def ray_room(o, d):
    """Distance from o along unit d to the room's walls or floor (inside the room)."""
    best = float("inf")
    for axis, lo, hi in ((0, 0.0, ROOM[0]), (1, 0.0, ROOM[1])):
        if d[axis] > 1e-9:
            best = min(best, (hi - o[axis]) / d[axis])
        elif d[axis] < -1e-9:
            best = min(best, (lo - o[axis]) / d[axis])
    if d[2] < -1e-9:
        best = min(best, -o[2] / d[2])
    z = o[2] + best * d[2]
    return best if z <= ROOM[2] else None


def room_cloud(stamp):
    pts = []
    for ring in range(16):
        el = math.radians(-15.0 + 2.0 * ring)
        for a in range(360):
            az = math.radians(a)
            d = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))
            t = ray_room(SENSOR, d)
            if t is None:
                t = 13.0  # no return: published beyond max range
            pts.append((d[0] * t, d[1] * t, d[2] * t, 100.0, ring))
    return make_cloud(pts, "lidar_link", stamp)


def make_cloud(pts, frame, stamp):
    fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
              PointField("z", 8, PointField.FLOAT32, 1),
              PointField("intensity", 12, PointField.FLOAT32, 1),
              PointField("ring", 16, PointField.UINT16, 1)]
    header = Header(frame_id=frame, stamp=stamp)
    return point_cloud2.create_cloud(header, fields, pts)


def cell(grid, x, y):
    i = int(math.floor((x - grid.info.origin.position.x) / grid.info.resolution))
    j = int(math.floor((y - grid.info.origin.position.y) / grid.info.resolution))
    if not (0 <= i < grid.info.width and 0 <= j < grid.info.height):
        return None
    return grid.data[j * grid.info.width + i]


class Latest:
    """Keeps the latest message of a topic and lets a test wait for a condition."""

    def __init__(self, topic, cls):
        self.msg = None
        self.count = 0
        self.cond = threading.Condition()
        rospy.Subscriber(topic, cls, self._cb, queue_size=10)

    def _cb(self, msg):
        with self.cond:
            self.msg = msg
            self.count += 1
            self.cond.notify_all()

    def wait(self, pred, timeout=15.0):
        deadline = rospy.Time.now().to_sec() + timeout
        with self.cond:
            while not (self.msg is not None and pred(self.msg)):
                left = deadline - rospy.Time.now().to_sec()
                if left <= 0 or rospy.is_shutdown():
                    return None
                self.cond.wait(min(left, 0.5))
            return self.msg


def stat(msg, key):
    for kv in msg.values:
        if kv.key == key:
            return float(kv.value)
    raise KeyError(key)


class OctomapServerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        server = rospy.get_param("~server", "octomap_server")
        cls.resolution = rospy.get_param("/%s/resolution" % server)
        cls.projected = Latest("projected_map", OccupancyGrid)
        cls.coverage = Latest("coverage_map", OccupancyGrid)
        cls.terrain = Latest("terrain_map", OccupancyGrid)
        cls.stats = Latest("/%s/stats" % server, DiagnosticStatus)
        cls.points = rospy.Publisher("points", PointCloud2, queue_size=5)
        cls.depth = rospy.Publisher("camera/depth/image_raw", Image, queue_size=5)
        cls.info = rospy.Publisher("camera/color/camera_info", CameraInfo, queue_size=1, latch=True)
        rospy.wait_for_service("/%s/reset" % server, 20.0)
        cls.reset = rospy.ServiceProxy("/%s/reset" % server, Empty)
        cls.save = rospy.ServiceProxy("/%s/save_map" % server, SaveMap)
        assert cls.stats.wait(lambda m: True, 20.0) is not None, "no ~stats"

    def publish_until(self, pub, msg, latest, pred, timeout=20.0):
        """Publishes msg (again every 2 s, until a subscriber got it) until pred holds."""
        deadline = rospy.Time.now().to_sec() + timeout
        while rospy.Time.now().to_sec() < deadline and not rospy.is_shutdown():
            pub.publish(msg)
            got = latest.wait(pred, 2.0)
            if got is not None:
                return got
        return None

    def test_1_map_coverage_nan_frames_save_reset(self):
        # 1. A room cloud -> latched projected_map in map with the configured resolution.
        received = stat(self.stats.msg, "clouds_received")
        grid = self.publish_until(
            self.points, room_cloud(rospy.Time.now()), self.projected,
            lambda g: cell(g, 5.0, 2.0) == 0)
        self.assertIsNotNone(grid, "no projected_map with free space around the sensor")
        self.assertEqual(grid.header.frame_id, "map")
        self.assertAlmostEqual(grid.info.resolution, self.resolution, places=5)
        self.assertEqual(cell(grid, 3.05, 2.05), 0)
        walls = [cell(grid, 3.05, y) for y in (-0.05, 0.05)] + [cell(grid, x, 2.05) for x in (5.95, 6.05)]
        self.assertIn(100, walls)
        self.assertNotIn(100, [cell(grid, x, 2.05) for x in (1.0, 2.0, 4.0, 5.0)])
        self.assertIn(cell(grid, 7.5, 2.05), (None, -1))  # behind the wall: unknown
        st = self.stats.wait(lambda m: stat(m, "clouds_inserted") >= 1)
        self.assertIsNotNone(st)
        self.assertGreater(stat(st, "clouds_received"), received)
        terrain = self.terrain.wait(lambda g: g.info.width == grid.info.width)
        self.assertIsNotNone(terrain, "no terrain_map with the projected_map's geometry")
        self.assertEqual(terrain.header.frame_id, "map")

        # 2. A depth frame (camera at (3, 2, 0.5) looking along +x at 2 m) -> coverage.
        info = CameraInfo(width=64, height=48, K=[40.0, 0, 32.0, 0, 40.0, 24.0, 0, 0, 1.0])
        info.header.frame_id = "camera_optical_frame"
        self.info.publish(info)
        img = Image(height=48, width=64, encoding="32FC1", is_bigendian=0, step=64 * 4)
        img.header.frame_id = "camera_optical_frame"
        img.data = struct.pack("<%df" % (64 * 48), *([2.0] * (64 * 48)))
        cov = self.publish_until(self.depth, img, self.coverage,
                                 lambda g: cell(g, 4.05, 2.05) in range(0, 100))
        self.assertIsNotNone(cov, "coverage_map never saw the cell in front of the camera")
        self.assertEqual(cell(cov, 2.05, 2.05), 100)  # behind the camera: mapped, never seen

        # 3. A cloud full of NaNs: counted, map unchanged.
        before = self.projected.msg
        count0 = self.projected.count
        st0 = self.stats.msg
        nan = float("nan")
        nan_cloud = make_cloud([(nan, nan, nan, 0.0, 0)] * 1000, "lidar_link", rospy.Time.now())
        n0 = stat(st0, "points_nonfinite")
        st = self.publish_until(self.points, nan_cloud, self.stats,
                                lambda m: stat(m, "points_nonfinite") >= n0 + 1000)
        self.assertIsNotNone(st, "NaN points not counted on ~stats")
        self.assertEqual(stat(st, "voxel_changes"), stat(st0, "voxel_changes"))
        # The maps are republished after every inserted cloud: compare that publication.
        after = self.projected.wait(lambda g: self.projected.count > count0)
        self.assertIsNotNone(after, "no projected_map after the NaN cloud")
        self.assertEqual(list(after.data), list(before.data))

        # 4. A cloud in a frame without a transform: dropped and counted.
        d0 = stat(self.stats.msg, "clouds_dropped_tf")
        lost = make_cloud([(1.0, 0.0, 0.0, 0.0, 0)], "nowhere", rospy.Time.now())
        st = self.publish_until(self.points, lost, self.stats,
                                lambda m: stat(m, "clouds_dropped_tf") >= d0 + 1)
        self.assertIsNotNone(st, "cloud without transform not counted as dropped")

        # 4b. A malformed cloud (data shorter than width * point_step): dropped and counted.
        b0 = stat(self.stats.msg, "clouds_dropped_bad")
        short = room_cloud(rospy.Time.now())
        short.data = short.data[: len(short.data) // 2]
        st = self.publish_until(self.points, short, self.stats,
                                lambda m: stat(m, "clouds_dropped_bad") >= b0 + 1)
        self.assertIsNotNone(st, "malformed cloud not counted as dropped")

        # 5. ~save_map writes an OctoMap .bt.
        path = os.path.join(tempfile.mkdtemp(), "room.bt")
        res = self.save(path)
        self.assertTrue(res.success, res.message)
        with open(path, "rb") as f:
            self.assertTrue(f.read(64).startswith(b"# Octomap OcTree binary file"))
        self.assertFalse(self.save("").success)

        # 6. ~reset clears the maps.
        count = self.projected.count
        self.reset()
        cleared = self.projected.wait(lambda g: self.projected.count > count)
        self.assertIsNotNone(cleared, "no projected_map after ~reset")
        self.assertTrue(all(v == -1 for v in cleared.data))
        cov = self.coverage.wait(lambda g: all(v == -1 for v in g.data))
        self.assertIsNotNone(cov, "coverage_map not cleared by ~reset")

    def test_2_bad_parameter_stops_node(self):
        # The node must refuse to start, naming the parameter, before advertising anything.
        if rospy.get_param("~variant", "node") == "nodelet":
            cmd = [roslib.packages.find_node("nodelet", "nodelet")[0], "standalone",
                   "go2_mapping/OctomapServerNodelet"]
        else:
            cmd = [roslib.packages.find_node("go2_mapping", "octomap_server_node")[0]]
        # Each case under its own name: "_param:=" values stay on the parameter server.
        for i, (args, name) in enumerate(((["_resolution:=-1.0"], "resolution"),
                           (["_sensor_model/hit:=0.3"], "sensor_model/hit"),
                           (["_coverage/saturation_count:=abc"], "coverage/saturation_count"))):
            proc = subprocess.run(cmd + ["__name:=bad_server_%d" % i] + args, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, timeout=30, env=os.environ.copy())
            out = proc.stdout.decode(errors="replace")
            self.assertNotEqual(proc.returncode, 0, out)
            self.assertIn(name, out)
            self.assertNotIn("octomap_server: resolution", out)  # never reached the start-up log


if __name__ == "__main__":
    rospy.init_node("test_octomap_server")
    rostest.rosrun("go2_mapping", "octomap_server", OctomapServerTest)
