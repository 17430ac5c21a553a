#!/usr/bin/python3
"""rostest (lockstep): the Go2 spawns at the end of a 1 m wide dead-end corridor facing the
end wall, too close to turn in place; the goal is 4.5 m behind it. The controller gets
itself out (REACHED) without a collision, and answers every odom with a status stamped
like the odom."""
import math
import unittest

import rospy
import rostest
from go2_msgs.msg import ControllerStatus, SimStatus
from nav_msgs.msg import Odometry, Path
from go2_msgs.msg import LockstepAck, TopicStamp
from std_msgs.msg import Header

from controller_test_util import Latest, make_path, wait_for_connections

GOAL = (2.5, 2.0)


class DeadEndTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_controller_dead_end")

    def test_escapes(self):
        odom = Latest("odom", Odometry)
        status = Latest("controller/status", ControllerStatus)
        sim = Latest("sim/status", SimStatus)
        pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        ack = rospy.Publisher("sim/lockstep_ack", LockstepAck, queue_size=10, tcp_nodelay=True)
        path = make_path([(7.02, 2.0), (4.0, 2.0), GOAL], rospy.Time(0, 5))
        pub.publish(path)
        # Hold step 0 until the plan can reach the controller and our ack the sim.
        self.assertTrue(wait_for_connections(pub, 60.0), "the controller did not subscribe to plan")
        self.assertTrue(wait_for_connections(ack, 60.0), "the sim did not subscribe to acks")
        self.assertTrue(wait_for_connections(status.sub, 60.0), "no controller/status publisher")
        # The plan is our output: the watermark announces it from step 1 on (lockstep protocol).
        ack.publish(LockstepAck(header=Header(stamp=rospy.Time(0), frame_id="tester"),
                                outputs=[TopicStamp(topic=pub.resolved_name, stamp=path.header.stamp)]))

        def final(msgs):
            return any(s.plan_stamp == path.header.stamp and s.state in (
                ControllerStatus.REACHED, ControllerStatus.ABORTED) for s in msgs)

        self.assertTrue(status.wait(final, 150.0), "no REACHED/ABORTED within 150 s wall")
        mine = [s for s in status.msgs if s.plan_stamp == path.header.stamp]
        end = [s for s in mine if s.state in (ControllerStatus.REACHED, ControllerStatus.ABORTED)][0]
        self.assertEqual(end.state, ControllerStatus.REACHED, end.message)
        self.assertLess(end.header.stamp.to_sec(), 60.0)  # sim time
        # every odom answered after our ack (we listen to controller/status by then) has
        # its status (same stamp)
        status_stamps = set(s.header.stamp for s in status.msgs)
        odom_stamps = [o.header.stamp for o in odom.msgs
                       if rospy.Time(0) < o.header.stamp <= end.header.stamp]
        self.assertGreater(len(odom_stamps), 100)
        missing = [t.to_sec() for t in odom_stamps if t not in status_stamps]
        self.assertEqual(missing, [])
        # no collision on the way out
        self.assertTrue(sim.wait(lambda m: len(m) > 0 and m[-1].header.stamp >= end.header.stamp,
                                 60.0))
        self.assertEqual(sim.msgs[-1].collision_count, 0)
        self.assertEqual(sim.msgs[-1].fall_count, 0)


if __name__ == "__main__":
    rostest.rosrun("go2_control", "controller_dead_end", DeadEndTest)
