#!/usr/bin/python3
"""A VictimCueArray published to the relay nodelet comes back on cues_out
with every field intact; only the nodelet publishes cues_out."""
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import Point
from go2_msgs.msg import VictimCue, VictimCueArray


class MsgsNodeletTest(unittest.TestCase):
    def test_relay_round_trip(self):
        got = []
        done = threading.Event()

        def on_msg(msg):
            got.append(msg)
            done.set()

        rospy.Subscriber("cues_out", VictimCueArray, on_msg)
        pub = rospy.Publisher("cues_in", VictimCueArray, queue_size=1, latch=True)
        msg = VictimCueArray()
        msg.header.frame_id = "map"
        msg.header.stamp = rospy.Time(12, 345)
        for i in range(3):
            c = VictimCue()
            c.header.frame_id = "map"
            c.id = i + 1
            c.position = Point(1.0 + i, -2.0, 0.25)
            c.confidence = 0.25 * (i + 1)
            c.range_m = 3.5
            c.source = "colour_blob"
            msg.cues.append(c)
        pub.publish(msg)
        self.assertTrue(done.wait(30.0), "no message on cues_out within 30 s")
        out = got[0]
        self.assertEqual(out.header.frame_id, "map")
        self.assertEqual(out.header.stamp, rospy.Time(12, 345))
        self.assertEqual(len(out.cues), 3)
        for i, c in enumerate(out.cues):
            self.assertEqual(c.id, i + 1)
            self.assertAlmostEqual(c.position.x, 1.0 + i)
            self.assertAlmostEqual(c.position.y, -2.0)
            self.assertAlmostEqual(c.position.z, 0.25)
            self.assertAlmostEqual(c.confidence, 0.25 * (i + 1), places=6)
            self.assertAlmostEqual(c.range_m, 3.5, places=6)
            self.assertEqual(c.source, "colour_blob")


if __name__ == "__main__":
    rospy.init_node("test_msgs_nodelet")
    rostest.rosrun("go2_rescue", "msgs_nodelet", MsgsNodeletTest)
