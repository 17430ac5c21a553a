#!/usr/bin/python3
"""rostest of the frontier planner as a periodic lockstep consumer.

The test is the simulator: every 0.1 s of sim time it publishes the lockstep
watermark (go2_msgs/LockstepWatermark: the map's stamp, and the controller status
once one exists), /clock and the robot's tf (map -> base) stamped with it, and at
every multiple of the planner's period (0.5 s) waits for the planner's ack
(go2_msgs/LockstepAck on sim/lockstep_ack, listing its plan and frontiers stamps).
The planner must ack exactly those times (frame_id "planner"), publish `plan`
and `frontiers` in every cycle (the plan re-sent with its unchanged stamp while
the goal stays), stamp frontiers with the cycle's sim time, and make the
replan after an ABORTED at the next boundary (its stamp is that boundary's time).
"""
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from go2_msgs.msg import ControllerStatus, FrontierArray, LockstepAck, LockstepWatermark, TopicStamp
from nav_msgs.msg import OccupancyGrid, Path
from rosgraph_msgs.msg import Clock

RES = 0.1
W, H = 160, 80
PERIOD_NS = 500000000
STEP_NS = 100000000


def corridor():
    data = [-1] * (W * H)
    for j in range(H):
        for i in range(W):
            cx, cy = (i + 0.5) * RES, (j + 0.5) * RES
            if 5.0 <= cx <= 11.0:
                if 3.0 <= cy <= 5.0:
                    data[j * W + i] = 0
                elif 2.8 <= cy < 3.0 or 5.0 < cy <= 5.2:
                    data[j * W + i] = 100
    msg = OccupancyGrid()
    msg.header.frame_id = "map"
    msg.info.resolution = RES
    msg.info.width = W
    msg.info.height = H
    msg.info.origin.orientation.w = 1.0
    msg.data = data
    return msg


class Recorder(object):
    def __init__(self):
        self.cond = threading.Condition()
        self.acks, self.plans, self.frontiers = [], [], []
        rospy.Subscriber("sim/lockstep_ack", LockstepAck, self._cb, callback_args=self.acks,
                         queue_size=100)
        rospy.Subscriber("plan", Path, self._cb, callback_args=self.plans, queue_size=100)
        rospy.Subscriber("frontiers", FrontierArray, self._cb, callback_args=self.frontiers,
                         queue_size=100)

    def _cb(self, msg, store):
        with self.cond:
            store.append(msg)
            self.cond.notify_all()

    def wait(self, pred, timeout_s):
        """Blocks until pred() holds (wall clock: sim time stands still here)."""
        end = time.monotonic() + timeout_s
        with self.cond:
            while not pred():
                left = end - time.monotonic()
                if left <= 0:
                    return False
                self.cond.wait(left)
            return True


class LockstepTest(unittest.TestCase):
    def test_planner_is_a_periodic_lockstep_consumer(self):
        rec = Recorder()
        clock_pub = rospy.Publisher("/clock", Clock, queue_size=10, latch=True)
        map_pub = rospy.Publisher("projected_map", OccupancyGrid, queue_size=1, latch=True)
        status_pub = rospy.Publisher("controller/status", ControllerStatus, queue_size=5)
        tf_pub = tf2_ros.TransformBroadcaster()
        wm_pub = rospy.Publisher("sim/lockstep_watermark", LockstepWatermark, queue_size=100)
        grid = corridor()
        map_pub.publish(grid)
        status_stamp = None
        # The planner subscribes to /clock only once its ack publisher is connected.
        end = time.monotonic() + 30.0
        while (clock_pub.get_num_connections() == 0 or status_pub.get_num_connections() == 0 or
               map_pub.get_num_connections() == 0 or wm_pub.get_num_connections() == 0):
            self.assertLess(time.monotonic(), end, "the planner never subscribed to its inputs")
            rec.wait(lambda: False, 0.01)  # poll the connection count

        first_goal = None
        aborted_at = None
        replanned_at = None
        for k in range(0, 41):  # 0 .. 4 s of sim time
            t_ns = k * STEP_NS
            stamp = rospy.Time(*divmod(t_ns, 1000000000))
            wm = LockstepWatermark()
            wm.header.stamp = stamp
            wm.step = k
            wm.topics.append(TopicStamp(topic="/projected_map", stamp=grid.header.stamp))
            if status_stamp is not None:
                wm.topics.append(TopicStamp(topic="/controller/status", stamp=status_stamp))
            wm_pub.publish(wm)
            clock_pub.publish(Clock(clock=stamp))
            tf = TransformStamped()
            tf.header.stamp = stamp
            tf.header.frame_id = "map"
            tf.child_frame_id = "base"
            tf.transform.translation.x = 7.5
            tf.transform.translation.y = 4.0
            tf.transform.rotation.w = 1.0
            tf_pub.sendTransform(tf)
            if t_ns % PERIOD_NS != 0:
                continue
            n = t_ns // PERIOD_NS + 1  # cycles so far
            ok = rec.wait(lambda: len(rec.acks) >= n, 15.0)
            self.assertTrue(ok, "no ack of %.1f s" % (t_ns * 1e-9))
            ack = rec.acks[n - 1]
            self.assertEqual(ack.header.frame_id, "planner")
            self.assertEqual(ack.header.stamp.to_nsec(), t_ns, "ack stamp is not the cycle's sim time")
            outs = dict((o.topic, o.stamp.to_nsec()) for o in ack.outputs)
            self.assertEqual(outs.get("/frontiers"), t_ns, "the ack does not announce the frontiers")
            self.assertIn("/plan", outs)
            # plan and frontiers of this cycle (published before the ack)
            ok = rec.wait(lambda: len(rec.plans) >= n and len(rec.frontiers) >= n, 10.0)
            self.assertTrue(ok, "plan / frontiers missing in the cycle at %.1f s" % (t_ns * 1e-9))
            fa = rec.frontiers[n - 1]
            self.assertEqual(fa.header.stamp.to_nsec(), t_ns)
            plan = rec.plans[n - 1]
            self.assertEqual(fa.plan_stamp, plan.header.stamp, "frontiers name another plan")
            # (a plan made at sim time 0 is stamped 1 ns: 0 means "no plan")
            self.assertLessEqual(plan.header.stamp.to_nsec(), max(t_ns, 1))
            self.assertGreater(plan.header.stamp.to_nsec(), 0)
            changed = n >= 2 and plan.header.stamp != rec.plans[n - 2].header.stamp
            if first_goal is None:
                if fa.mission_state == "waiting":
                    # the map may arrive after the first boundary: a stamped empty plan
                    self.assertEqual(len(plan.poses), 0)
                    self.assertLessEqual(n, 2, "no goal in the first two cycles")
                    continue
                first_goal = n
                self.assertGreaterEqual(len(plan.poses), 2, "no plan with the first goal")
                self.assertEqual(fa.goal_switch_reason, "first_goal")
                self.assertEqual(fa.mission_state, "exploring")
            elif aborted_at is None:
                # same goal: the same plan re-sent, unchanged stamp
                self.assertFalse(changed)
            if aborted_at is not None and changed:
                # The replan after ABORTED happens at a boundary (its stamp is the
                # boundary's sim time), not when the status arrived (that would
                # be 1 ns after the aborted plan's cycle).
                self.assertIsNone(replanned_at, "a second new plan")
                replanned_at = n
                self.assertEqual(plan.header.stamp.to_nsec(), t_ns)
                self.assertEqual(fa.goal_switch_reason, "blacklisted")
            if n == first_goal + 3:
                st = ControllerStatus()
                st.header.stamp = stamp
                st.state = ControllerStatus.ABORTED
                st.plan_stamp = plan.header.stamp
                st.message = "test: blocked"
                status_pub.publish(st)
                status_stamp = stamp  # announced by the next boundary's watermark
                aborted_at = n
        self.assertEqual(len(rec.acks), 9)
        self.assertIsNotNone(replanned_at, "no new plan after ABORTED")
        stamps = sorted(set(p.header.stamp.to_nsec() for p in rec.plans if p.poses))
        self.assertEqual(len(stamps), 2, stamps)  # the first plan and the replan
        self.assertTrue(all(a.header.stamp.to_nsec() % PERIOD_NS == 0 for a in rec.acks))


if __name__ == "__main__":
    rospy.init_node("test_lockstep")
    rostest.rosrun("go2_frontier", "frontier_planner_lockstep", LockstepTest)
