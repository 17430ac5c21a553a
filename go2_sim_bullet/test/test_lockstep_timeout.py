#!/usr/bin/python3
"""rostest: in lockstep, a required consumer that never answers ('ghost') stops the
simulation at the step it is required at and, after the wall-clock timeout, the sim
reports an error naming it on sim/status (latched) and shuts down; the consumer that
did answer ('controller') is not named."""
import threading
import unittest

import rospy
import rostest
from go2_msgs.msg import SimStatus

from lockstep_consumer import ScriptedConsumer


class LockstepTimeoutTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_lockstep_timeout")

    def test_stalled_consumer_is_named(self):
        errors = []
        got = threading.Event()

        def on_status(msg):
            if msg.message.startswith("ERROR"):
                errors.append(msg)
                got.set()

        rospy.Subscriber("sim/status", SimStatus, on_status, queue_size=10)
        controller = ScriptedConsumer("", 1000)
        self.assertTrue(got.wait(40.0), "no lockstep error on sim/status")
        text = errors[0].message
        self.assertIn("lockstep", text)
        self.assertIn("consumer 'ghost'", text)
        self.assertNotIn("'controller'", text)
        # ghost is required every 0.1 s from step 0: the sim never got past step 0
        self.assertIn("step 0 ", text)
        self.assertEqual([o[0] for o in controller.odoms], [0])
        self.assertEqual(errors[0].sim_time_s, 0.0)
        self.assertTrue(errors[0].rigid_base)  # the launch file sets ~rigid_base


if __name__ == "__main__":
    rostest.rosrun("go2_sim_bullet", "lockstep_timeout", LockstepTimeoutTest)
