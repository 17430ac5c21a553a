#!/usr/bin/python3
"""rostest: with odom_drift (scale_error 0.25) odom reads 1.25 x the distance walked, and with
correct_map_to_odom the map -> base chain (map->odom * odom->base) is the ground truth
(it reads the true distance)."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry


class OdomDriftTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_odom_drift")

    def test_drift(self):
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        odoms = []
        rospy.Subscriber("odom", Odometry, odoms.append, queue_size=100)
        pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        t0 = buf.lookup_transform("map", "base", rospy.Time(0), rospy.Duration(20.0))
        while not odoms:
            rospy.sleep(0.1)
        o0 = odoms[-1].pose.pose.position
        cmd = Twist()
        cmd.linear.x = 0.5
        end = rospy.Time.now() + rospy.Duration(4.0)
        rate = rospy.Rate(20)
        while rospy.Time.now() < end:
            pub.publish(cmd)
            rate.sleep()
        pub.publish(Twist())
        # Wait (sim time, bounded) until the robot has come to rest.
        end = rospy.Time.now() + rospy.Duration(5.0)
        while rospy.Time.now() < end:
            v = odoms[-1].twist.twist.linear
            if math.hypot(v.x, v.y) < 0.02:
                break
            rate.sleep()
        o1 = odoms[-1].pose.pose.position
        t1 = buf.lookup_transform("map", "base", odoms[-1].header.stamp, rospy.Duration(5.0))
        d_odom = math.hypot(o1.x - o0.x, o1.y - o0.y)
        a, b = t0.transform.translation, t1.transform.translation
        d_true = math.hypot(b.x - a.x, b.y - a.y)
        self.assertGreater(d_true, 1.0)
        self.assertAlmostEqual(d_odom / d_true, 1.25, delta=0.04)


if __name__ == "__main__":
    rostest.rosrun("go2_sim_bullet", "odom_drift", OdomDriftTest)
