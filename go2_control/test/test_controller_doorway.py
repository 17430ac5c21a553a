#!/usr/bin/python3
"""rostest: the real sim (S1, multibody Go2, lidar) and the controller node (cmd_vel mode):
the Go2 follows a path from the corridor through the 0.85 m door into the south-west room,
REACHED with the plan's stamp and seq, no collision and no fall on sim/status."""
import math
import unittest

import rospy
import rostest
from go2_msgs.msg import ControllerStatus, SimStatus
from nav_msgs.msg import Odometry, Path

from controller_test_util import Latest, arc, make_path

GOAL = (2.5, 3.0)


class DoorwayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_controller_doorway")

    def test_through_the_door(self):
        odom = Latest("odom", Odometry)
        status = Latest("controller/status", ControllerStatus)
        sim = Latest("sim/status", SimStatus)
        self.assertTrue(odom.wait(lambda m: len(m) > 0, 60.0), "no odom from the sim")
        p = odom.msgs[-1].pose.pose.position
        pts = [(p.x, p.y)] + arc(2.0, 5.5, 0.5, math.pi / 2, 0.0) + [(2.5, 4.5), GOAL]
        pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        path = make_path(pts, rospy.Time.now())
        pub.publish(path)
        stamp = path.header.stamp

        def reached(msgs):
            return any(s.plan_stamp == stamp and s.state == ControllerStatus.REACHED for s in msgs)

        ok = status.wait(lambda m: reached(m) or any(
            s.plan_stamp == stamp and s.state == ControllerStatus.ABORTED for s in m), 90.0)
        self.assertTrue(ok, "no REACHED/ABORTED within 90 s wall")
        final = [s for s in status.msgs if s.plan_stamp == stamp][-1]
        self.assertEqual(final.state, ControllerStatus.REACHED, final.message)
        self.assertAlmostEqual(final.goal.position.x, GOAL[0], places=6)
        q = odom.msgs[-1].pose.pose.position
        self.assertLess(math.hypot(q.x - GOAL[0], q.y - GOAL[1]), 0.35)
        self.assertLess(q.y, 4.6)  # in the room, south of the wall at y = 5
        # the odometer counts the walk (about 4 m)
        self.assertGreater(final.path_length_m, 3.0)
        # no collision, no fall (sim/status is latched, 2 Hz of sim time)
        t_end = odom.msgs[-1].header.stamp
        self.assertTrue(sim.wait(lambda m: len(m) > 0 and m[-1].header.stamp >= t_end, 30.0))
        self.assertEqual(sim.msgs[-1].collision_count, 0)
        self.assertEqual(sim.msgs[-1].fall_count, 0)


if __name__ == "__main__":
    rostest.rosrun("go2_control", "controller_doorway", DoorwayTest)
