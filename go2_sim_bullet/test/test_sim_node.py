#!/usr/bin/python3
"""rostest: the sim node advances /clock, publishes joint_states and odom->base, walks ~2 m."""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from go2_msgs.msg import SimStatus, VictimArray
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState


class Latest:
    """Keeps the last message of a topic and signals its arrival."""

    def __init__(self, topic, cls):
        self.msg = None
        self.count = 0
        self.event = threading.Event()
        self.sub = rospy.Subscriber(topic, cls, self.cb, queue_size=10)

    def cb(self, msg):
        self.msg = msg
        self.count += 1
        self.event.set()

    def wait(self, timeout=20.0):
        assert self.event.wait(timeout), "no message on %s" % self.sub.name
        return self.msg


class SimNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_node")

    def test_s1(self):
        clock = Latest("/clock", Clock)
        joints = Latest("joint_states", JointState)
        odom = Latest("odom", Odometry)
        status = Latest("sim/status", SimStatus)
        victims = Latest("sim/ground_truth/victims", VictimArray)
        # /clock advances.
        t0 = clock.wait().clock.to_sec()
        n0 = clock.count
        while clock.count < n0 + 20:
            clock.event.clear()
            clock.wait()
        self.assertGreater(clock.msg.clock.to_sec(), t0)
        # joint_states: 12 joints, finite.
        js = joints.wait()
        self.assertEqual(len(js.name), 12)
        self.assertEqual(len(js.position), 12)
        self.assertTrue(all(math.isfinite(p) for p in js.position))
        # odom -> base transform.
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        tr = buf.lookup_transform("odom", "base", rospy.Time(0), rospy.Duration(10.0))
        self.assertGreater(tr.transform.translation.z, 0.2)
        # Ground truth: S1 has one victim.
        self.assertEqual(len(victims.wait().victims), 1)
        # Walk ~2 m forward at 0.5 m/s.
        start = odom.wait()
        p0 = start.pose.pose.position
        q = start.pose.pose.orientation
        yaw0 = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        ts = start.header.stamp.to_sec()
        pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        cmd = Twist()
        cmd.linear.x = 0.5
        forward = 0.0
        lateral = 0.0
        rate = rospy.Rate(50)  # sim time: 50 Hz sim == 12.5 Hz wall at 4x
        while not rospy.is_shutdown():
            pub.publish(cmd)
            rate.sleep()
            p = odom.msg.pose.pose.position
            dx, dy = p.x - p0.x, p.y - p0.y
            forward = dx * math.cos(yaw0) + dy * math.sin(yaw0)
            lateral = -dx * math.sin(yaw0) + dy * math.cos(yaw0)
            elapsed = odom.msg.header.stamp.to_sec() - ts
            if forward >= 2.0 or elapsed > 12.0:
                break
        pub.publish(Twist())
        self.assertGreaterEqual(forward, 2.0, "walked only %.2f m in %.1f s" % (forward, elapsed))
        # 0.5 m/s plus acceleration: 2 m in 4-6 s of sim time.
        self.assertLess(elapsed, 6.5)
        self.assertLess(abs(lateral), 0.3)
        st = status.wait()
        self.assertEqual(st.fall_count, 0)
        self.assertNotEqual(st.state, SimStatus.FALLEN)
        self.assertFalse(st.rigid_base)  # the multibody by default


if __name__ == "__main__":
    rostest.rosrun("go2_sim_bullet", "sim_node_s1", SimNodeTest)
