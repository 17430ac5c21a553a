#!/usr/bin/python3
"""rostest: two lockstep runs (namespaces run_a, run_b: each the real sim on S1 with the
same seeds, robot_state_publisher and the controller node) given the same plan produce
identical odometry, step for step, and the controller drove the robot along the plan."""
import unittest

import rospy
import rostest
from go2_msgs.msg import ControllerStatus
from nav_msgs.msg import Odometry, Path
from go2_msgs.msg import LockstepAck, TopicStamp
from std_msgs.msg import Header

from controller_test_util import Latest, make_path, wait_for_connections

STEPS = 400  # 8 s of sim time


def key(o):
    p, q = o.pose.pose.position, o.pose.pose.orientation
    v, w = o.twist.twist.linear, o.twist.twist.angular
    return (o.header.stamp.to_nsec(), p.x, p.y, p.z, q.x, q.y, q.z, q.w, v.x, v.y, v.z, w.x, w.y, w.z)


def delivered(msgs):
    # The odometry as published: a latched message that rospy delivered twice (a second
    # connection made while the first was set up) is one publication, so an exact repeat
    # of the previous message is dropped; a different message with the same stamp is kept
    # (and fails the stamp check below).
    out = []
    for k in (key(o) for o in msgs):
        if not out or out[-1] != k:
            out.append(k)
    return out


class LockstepTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_controller_lockstep")

    def test_identical_odometry(self):
        runs = {}
        for ns in ("run_a", "run_b"):
            r = {"odom": Latest(ns + "/odom", Odometry),
                 "status": Latest(ns + "/controller/status", ControllerStatus),
                 "plan": rospy.Publisher(ns + "/plan", Path, queue_size=1, latch=True),
                 "ack": rospy.Publisher(ns + "/sim/lockstep_ack", LockstepAck, queue_size=10,
                                        tcp_nodelay=True)}
            # Applied by the controller at the first odom stamped >= 1 s: the same step in
            # both runs, whenever the message arrives before it.
            r["plan"].publish(make_path([(1.0, 6.0), (3.0, 6.0), (4.5, 6.4)], rospy.Time(1, 0)))
            runs[ns] = r
        for ns, r in runs.items():
            self.assertTrue(wait_for_connections(r["plan"], 60.0), ns + ": no plan subscriber")
            self.assertTrue(wait_for_connections(r["ack"], 60.0), ns + ": no ack subscriber")
            # The plan is our output: announced by the watermark from step 1 on.
            r["ack"].publish(LockstepAck(
                header=Header(stamp=rospy.Time(0), frame_id="tester"),
                outputs=[TopicStamp(topic=r["plan"].resolved_name, stamp=rospy.Time(1, 0))]))
        for ns, r in runs.items():
            self.assertTrue(r["odom"].wait(lambda m: len(delivered(m)) >= STEPS, 150.0),
                            "%s: only %d odoms" % (ns, len(r["odom"].msgs)))
        a = delivered(runs["run_a"]["odom"].msgs)[:STEPS]
        b = delivered(runs["run_b"]["odom"].msgs)[:STEPS]
        self.assertEqual([k[0] for k in a], [i * 20000000 for i in range(STEPS)])
        for k, (oa, ob) in enumerate(zip(a, b)):
            self.assertEqual(oa, ob, "odometry differs at step %d" % k)
        # the controller drove it: more than 1.5 m along +x, statuses ACTIVE for the plan
        self.assertGreater(a[-1][1] - a[0][1], 1.5)
        states = set(s.state for s in runs["run_a"]["status"].msgs if s.plan_stamp == rospy.Time(1, 0))
        self.assertIn(ControllerStatus.ACTIVE, states)
        self.assertNotIn(ControllerStatus.ABORTED, states)


if __name__ == "__main__":
    rostest.rosrun("go2_control", "controller_lockstep", LockstepTest)
