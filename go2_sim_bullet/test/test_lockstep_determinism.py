#!/usr/bin/python3
"""rostest: two lockstep sims (namespaces run_a, run_b; same scenario and seed) driven by
the same scripted consumer give bit-identical odom sequences, one per step, no step
skipped; the mapper (triggered by points) acknowledges every scan and the victim node
(triggered by the camera: async render, 0.08 s latency) every frame, identical in both."""
import math
import unittest

import rospy
import rostest

from lockstep_consumer import ScriptedConsumer

STEPS = 150  # 3 s of sim time at 0.02 s per step


class LockstepDeterminismTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_lockstep_determinism")

    def test_identical_runs(self):
        runs = [ScriptedConsumer(ns, STEPS, mapper="mapper", victims="victims") for ns in ("run_a", "run_b")]
        for r in runs:
            self.assertTrue(r.done.wait(50.0), "%s: only %d odom messages" % (r.ns, len(r.odoms)))
        a, b = runs[0].odoms, runs[1].odoms
        # one odom per lockstep step, from step 0, none skipped or repeated
        for r in runs:
            stamps = [o[0] for o in r.odoms]
            self.assertEqual(stamps, [k * 20000000 for k in range(STEPS)], r.ns)
        self.assertEqual(len(a), len(b))
        for k, (oa, ob) in enumerate(zip(a, b)):
            self.assertEqual(oa, ob, "odom differs at step %d" % k)
        # the script did something: walked forward and turned
        dist = math.hypot(a[-1][1] - a[0][1], a[-1][2] - a[0][2])
        self.assertGreater(dist, 0.5)
        # every scan up to the end was seen (10 Hz: stamps 0.1, 0.2, ...; none at 0) in both runs
        for r in runs:
            self.assertGreaterEqual(len(r.scans), 24, r.ns)
            self.assertEqual(r.scans[:24], [round(0.1 * (i + 1), 6) for i in range(24)], r.ns)
            # camera frames stamped 0.1, 0.2, ... each delivered 0.08 s later
            self.assertGreaterEqual(len(r.frames), 24, r.ns)
            self.assertEqual([f[0] for f in r.frames[:24]],
                             [(i + 1) * 100000000 for i in range(24)])
        self.assertEqual(runs[0].frames[:24], runs[1].frames[:24])
        self.assertGreater(len(set(f[1] for f in runs[0].frames[:24])), 5)  # the view changes


if __name__ == "__main__":
    rostest.rosrun("go2_sim_bullet", "lockstep_determinism", LockstepDeterminismTest)
