#!/usr/bin/python3
"""rostest with the real simulator and the victim node (victims_confirm.test,
victims_distractor.test). mode victim: a CONFIRMED track within 0.4 m of the ground truth
before ~deadline_sim_s, exactly one. mode distractor: over ~observe_sim_s no track is ever
CONFIRMED and the track at ~target ends REJECTED. Waits on messages, never fixed sleeps."""
import math
import threading
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticStatus
from go2_msgs.msg import Victim, VictimArray, VictimCueArray

WALL_TIMEOUT_S = 70.0


class VictimsSimTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_victims_sim")

    def setUp(self):
        self.lock = threading.Lock()
        self.tracks = []  # VictimArray messages in arrival order
        self.cues = []
        self.truth = None
        self.stats = None
        self.event = threading.Event()
        self.condition = lambda: False
        rospy.Subscriber("victims/tracks", VictimArray, self.on_tracks, queue_size=100)
        rospy.Subscriber("victims/cues", VictimCueArray, self.on_cues, queue_size=100)
        rospy.Subscriber("sim/ground_truth/victims", VictimArray, self.on_truth, queue_size=1)
        rospy.Subscriber("victims/stats", DiagnosticStatus, self.on_stats, queue_size=10)

    def on_tracks(self, msg):
        with self.lock:
            self.tracks.append(msg)
            if self.condition():
                self.event.set()

    def on_cues(self, msg):
        with self.lock:
            self.cues.append(msg)

    def on_truth(self, msg):
        self.truth = msg

    def on_stats(self, msg):
        self.stats = {kv.key: int(kv.value) for kv in msg.values}

    def wait(self, condition):
        with self.lock:
            self.condition = condition
            if condition():
                return True
        return self.event.wait(WALL_TIMEOUT_S)

    @staticmethod
    def confirmed(msg):
        return [v for v in msg.victims if v.state == Victim.CONFIRMED]

    def test_victims(self):
        mode = rospy.get_param("~mode")
        if mode == "victim":
            self.check_victim(rospy.get_param("~deadline_sim_s"))
        else:
            self.check_distractor(rospy.get_param("~observe_sim_s"), rospy.get_param("~target"))

    def check_victim(self, deadline_s):
        last = lambda: self.tracks[-1] if self.tracks else None
        ok = self.wait(lambda: last() is not None and (
            self.confirmed(last()) or last().header.stamp.to_sec() > deadline_s))
        self.assertTrue(ok, "no victims/tracks past %.1f s sim time (got %d)" % (deadline_s, len(self.tracks)))
        with self.lock:
            msg = self.tracks[-1]
        conf = self.confirmed(msg)
        self.assertEqual(len(conf), 1, "confirmed tracks at %.2f s: %s" % (msg.header.stamp.to_sec(), msg))
        self.assertLessEqual(conf[0].confirmed_stamp.to_sec(), deadline_s)
        self.assertGreaterEqual(conf[0].observation_count, 5)
        self.assertEqual(msg.header.frame_id, "map")
        deadline = rospy.get_time() + 10.0
        while self.truth is None and rospy.get_time() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        self.assertIsNotNone(self.truth, "no ground truth")
        gt = self.truth.victims[0].position
        err = math.hypot(conf[0].position.x - gt.x, conf[0].position.y - gt.y)
        self.assertLess(err, 0.4, "confirmed at (%.2f, %.2f), truth (%.2f, %.2f)" % (
            conf[0].position.x, conf[0].position.y, gt.x, gt.y))
        # Before the confirmation the track was a tentative cue for R(f).
        with self.lock:
            tentative = [c for m in self.cues for c in m.cues if c.id == conf[0].id]
        self.assertTrue(tentative, "the track never appeared on victims/cues")
        self.assertTrue(all(0.0 <= c.confidence <= 1.0 for c in tentative))
        self.assertIsNotNone(self.stats)
        self.assertGreater(self.stats["frames_processed"], 5)

    def check_distractor(self, observe_s, target):
        ok = self.wait(lambda: self.tracks and self.tracks[-1].header.stamp.to_sec() >= observe_s)
        self.assertTrue(ok, "victims/tracks did not reach %.1f s sim time" % observe_s)
        with self.lock:
            msgs = list(self.tracks)
            cues = list(self.cues)
        self.assertGreater(len(msgs), 30)
        for m in msgs:
            self.assertEqual(self.confirmed(m), [], "a distractor was confirmed at %.2f s" % m.header.stamp.to_sec())
        near = [v for v in msgs[-1].victims
                if math.hypot(v.position.x - target[0], v.position.y - target[1]) < 1.0]
        self.assertEqual(len(near), 1, str(msgs[-1]))
        self.assertEqual(near[0].state, Victim.REJECTED, str(near[0]))
        # Seen as a (weak) cue first, not any more once rejected.
        ids = [c.id for m in cues for c in m.cues]
        self.assertIn(near[0].id, ids)
        self.assertNotIn(near[0].id, [c.id for c in cues[-1].cues])


if __name__ == "__main__":
    rostest.rosrun("go2_victims", "victims_sim", VictimsSimTest)
