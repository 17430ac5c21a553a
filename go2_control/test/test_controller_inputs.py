#!/usr/bin/python3
"""rostest: the controller node with the real sim (S1, cmd_vel mode) given bad and edge
inputs through ROS: a plan in another frame and a plan whose goal is an obstacle of
projected_map are ABORTED at once with the reason; a point cloud with a wrong field type
is counted on ~stats and skipped; an empty plan cancels (IDLE); the node keeps working
(a valid plan is REACHED afterwards)."""
import struct
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticStatus
from go2_msgs.msg import ControllerStatus
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from sensor_msgs.msg import PointCloud2, PointField

from controller_test_util import Latest, make_path, wait_for_connections


def stat(stats, key):
    if not stats.msgs:
        return None
    for kv in stats.msgs[-1].values:
        if kv.key == key:
            return float(kv.value)
    return None


class InputsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_controller_inputs")

    def final_status(self, status, stamp, states, timeout=30.0):
        ok = status.wait(lambda m: any(s.plan_stamp == stamp and s.state in states for s in m),
                         timeout)
        self.assertTrue(ok, "no status %s for the plan stamped %s" % (states, stamp.to_sec()))
        return [s for s in status.msgs if s.plan_stamp == stamp and s.state in states][0]

    def test_bad_and_edge_inputs(self):
        odom = Latest("odom", Odometry)
        status = Latest("controller/status", ControllerStatus)
        stats = Latest("controller/stats", DiagnosticStatus)
        plan_pub = rospy.Publisher("plan", Path, queue_size=5)
        grid_pub = rospy.Publisher("projected_map", OccupancyGrid, queue_size=1, latch=True)
        cloud_pub = rospy.Publisher("points", PointCloud2, queue_size=5)
        self.assertTrue(odom.wait(lambda m: len(m) > 0, 60.0), "no odom")
        self.assertTrue(wait_for_connections(plan_pub) and wait_for_connections(grid_pub) and
                        wait_for_connections(cloud_pub), "the controller did not subscribe")
        p = odom.msgs[-1].pose.pose.position

        # 1. a plan in another frame
        bad = make_path([(p.x, p.y), (p.x + 1.0, p.y)], rospy.Time.now(), frame="odom")
        plan_pub.publish(bad)
        s = self.final_status(status, bad.header.stamp, (ControllerStatus.ABORTED,))
        self.assertIn("frame 'odom'", s.message)

        # 2. the goal on an obstacle cell of projected_map
        grid = OccupancyGrid()
        grid.header.stamp = rospy.Time.now()
        grid.header.frame_id = "map"
        grid.info.resolution = 0.1
        grid.info.width, grid.info.height = 180, 120
        grid.info.origin.orientation.w = 1.0
        data = [0] * (180 * 120)
        gx, gy = p.x + 1.5, p.y
        data[int(gy / 0.1) * 180 + int(gx / 0.1)] = 100
        grid.data = data
        grid_pub.publish(grid)  # used from the next odom: at the plan or just after it
        inside = make_path([(p.x, p.y), (gx, gy)], rospy.Time.now())
        plan_pub.publish(inside)
        s = self.final_status(status, inside.header.stamp, (ControllerStatus.ABORTED,))
        self.assertIn("projected_map", s.message)

        # 3. a point cloud whose x is float64: counted, skipped
        cloud = PointCloud2()
        cloud.header.stamp = rospy.Time.now()
        cloud.header.frame_id = "lidar_link"
        cloud.height, cloud.width = 1, 2
        cloud.fields = [PointField("x", 0, PointField.FLOAT64, 1),
                        PointField("y", 8, PointField.FLOAT32, 1),
                        PointField("z", 12, PointField.FLOAT32, 1)]
        cloud.point_step, cloud.row_step = 16, 32
        cloud.data = struct.pack("<dff", 1.0, 0.0, 0.0) * 2
        cloud_pub.publish(cloud)
        self.assertTrue(stats.wait(lambda m: (stat(stats, "scans_bad_encoding") or 0) >= 1, 30.0),
                        "bad cloud not counted on ~stats")

        # 4. a valid plan, then an empty plan: PREEMPTED + IDLE (cancel)
        p = odom.msgs[-1].pose.pose.position
        far = make_path([(p.x, p.y), (p.x + 3.0, p.y)], rospy.Time.now())
        plan_pub.publish(far)
        self.final_status(status, far.header.stamp, (ControllerStatus.ACTIVE,))
        empty = Path()
        empty.header.stamp = rospy.Time.now()
        empty.header.frame_id = "map"
        plan_pub.publish(empty)
        s = self.final_status(status, empty.header.stamp, (ControllerStatus.IDLE,))
        self.assertIn("cancel", s.message)
        self.final_status(status, far.header.stamp, (ControllerStatus.PREEMPTED,))

        # 5. still working: a short valid plan is REACHED
        p = odom.msgs[-1].pose.pose.position
        ok = make_path([(p.x, p.y), (p.x + 0.8, p.y)], rospy.Time.now())
        plan_pub.publish(ok)
        s = self.final_status(status, ok.header.stamp,
                              (ControllerStatus.REACHED, ControllerStatus.ABORTED), 60.0)
        self.assertEqual(s.state, ControllerStatus.REACHED, s.message)


if __name__ == "__main__":
    rostest.rosrun("go2_control", "controller_inputs", InputsTest)
