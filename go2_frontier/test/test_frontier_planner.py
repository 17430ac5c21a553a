#!/usr/bin/python3
"""rostest of the frontier_planner nodelet on a synthetic corridor map.

The corridor (x in [5, 11] m, y in [3, 5] m) opens on unknown space at both
ends; the robot stands at (7.5, 4), nearer the west end, and a strong victim
cue lies just past the east end, so the situation-aware scorer must choose the
east frontier. Aborting that goal must blacklist it and move the plan west; a
fully known map must end the exploration.
"""
import os
import subprocess
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from go2_msgs.msg import ControllerStatus, FrontierArray, VictimCue, VictimCueArray
from nav_msgs.msg import OccupancyGrid, Path
from visualization_msgs.msg import Marker, MarkerArray

RES = 0.1
W, H = 160, 80


def grid(fill):
    return [fill] * (W * H)


def box(data, x0, y0, x1, y1, v):
    for j in range(H):
        for i in range(W):
            cx, cy = (i + 0.5) * RES, (j + 0.5) * RES
            if x0 <= cx <= x1 and y0 <= cy <= y1:
                data[j * W + i] = v


def corridor(closed=False):
    data = grid(100 if closed else -1)
    box(data, 5.0, 3.0, 11.0, 5.0, 0)
    box(data, 5.0, 2.8, 11.0, 3.0, 100)
    box(data, 5.0, 5.0, 11.0, 5.2, 100)
    if closed:
        box(data, 4.8, 2.8, 5.0, 5.2, 100)
        box(data, 11.0, 2.8, 11.2, 5.2, 100)
    msg = OccupancyGrid()
    msg.header.frame_id = "map"
    msg.header.stamp = rospy.Time.now()
    msg.info.resolution = RES
    msg.info.width = W
    msg.info.height = H
    msg.info.origin.orientation.w = 1.0
    msg.data = data
    return msg


class Latest(object):
    """Keeps the last message of a topic; wait() blocks until a predicate holds."""

    def __init__(self, topic, cls):
        self.msg = None
        self.all = []  # every message, for wait_any
        self.cond = threading.Condition()
        rospy.Subscriber(topic, cls, self._cb, queue_size=50)

    def _cb(self, msg):
        with self.cond:
            self.msg = msg
            self.all = self.all[-999:] + [msg]
            self.cond.notify_all()

    def wait_any(self, pred, timeout):
        """Blocks until any message received so far satisfies pred."""
        deadline = rospy.get_time() + timeout
        with self.cond:
            while True:
                for m in self.all:
                    if pred(m):
                        return m
                left = deadline - rospy.get_time()
                if left <= 0:
                    return None
                self.cond.wait(left)

    def wait(self, pred, timeout):
        deadline = rospy.get_time() + timeout
        with self.cond:
            while self.msg is None or not pred(self.msg):
                left = deadline - rospy.get_time()
                if left <= 0:
                    return None
                self.cond.wait(left)
            return self.msg


class FrontierPlannerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.frame_id = "map"
        t.header.stamp = rospy.Time.now()
        t.child_frame_id = "base"
        t.transform.translation.x = 7.5
        t.transform.translation.y = 4.0
        t.transform.rotation.w = 1.0
        cls.tf.sendTransform(t)
        cls.frontiers = Latest("frontiers", FrontierArray)
        cls.plan = Latest("plan", Path)
        cls.markers = Latest("frontier_markers", MarkerArray)
        cls.map_pub = rospy.Publisher("projected_map", OccupancyGrid, queue_size=1, latch=True)
        cls.cue_pub = rospy.Publisher("victims/cues", VictimCueArray, queue_size=1, latch=True)
        cls.status_pub = rospy.Publisher("controller/status", ControllerStatus, queue_size=5,
                                         latch=True)
        cues = VictimCueArray()
        cues.header.frame_id = "map"
        cue = VictimCue()
        cue.header.frame_id = "map"
        cue.position.x, cue.position.y = 12.0, 4.0
        cue.confidence = 0.9
        cues.cues.append(cue)
        cls.cue_pub.publish(cues)
        cls.map_pub.publish(corridor())

    def test_1_frontiers_plan_markers(self):
        # Wait until the cue is in and the choice has settled on the argmax (a
        # challenger must win switch_confirm_cycles cycles in a row to take over).
        def settled(m):
            return (m.selected_id >= 0 and len(m.frontiers) >= 2 and
                    max(f.rescue_relevance for f in m.frontiers) > 0.5 and
                    [f for f in m.frontiers if f.id == m.selected_id][0].score ==
                    max(f.score for f in m.frontiers))
        fa = self.frontiers.wait(settled, 30.0)
        self.assertIsNotNone(fa, "no FrontierArray with a selection and the cue within 30 s")
        self.assertEqual(fa.method, "go2_frontier/SituationAwareScorer")
        self.assertFalse(fa.exploration_finished)
        sel = [f for f in fa.frontiers if f.id == fa.selected_id][0]
        self.assertGreater(sel.goal.position.x, 10.0, "SA should follow the cue east")
        self.assertEqual(sel.score, max(f.score for f in fa.frontiers))
        for f in fa.frontiers:
            for v in (f.info_gain_norm, f.observation_deficit_norm, f.rescue_relevance_norm,
                      f.terrain_penalty_norm, f.terrain_uncertainty_norm, f.travel_cost_norm,
                      f.terrain_uncertainty, f.terrain_max):
                self.assertGreaterEqual(v, 0.0)
                self.assertLessEqual(v, 1.0)
            self.assertGreater(f.travel_cost, 0.0)
            self.assertGreater(f.info_gain, 0.0)
            self.assertEqual(f.size_cells, len(f.cells))
        plan = self.plan.wait(lambda p: len(p.poses) >= 2 and
                              p.poses[-1].pose.position.x > 10.0, 10.0)
        self.assertIsNotNone(plan, "no plan to the east frontier")
        self.assertEqual(plan.header.frame_id, "map")
        # The plan's id is its header.stamp (sim time of its cycle, unique per
        # plan), and the frontier log names the plan in force by that id.
        self.assertGreater(plan.header.stamp.to_nsec(), 0)
        same = self.frontiers.wait(lambda m: m.plan_stamp == plan.header.stamp, 10.0)
        self.assertIsNotNone(same, "no FrontierArray naming the plan's stamp as the plan in force")
        self.assertEqual(same.mission_state, "exploring")
        self.assertLess(abs(plan.poses[0].pose.position.x - 7.5), 0.2)
        self.assertLess(abs(plan.poses[-1].pose.position.x - sel.goal.position.x), 1e-6)
        ma = self.markers.wait(lambda m: any(k.type == Marker.ARROW for k in m.markers), 10.0)
        self.assertIsNotNone(ma, "no goal marker")
        types = set(k.type for k in ma.markers)
        for t in (Marker.CUBE_LIST, Marker.TEXT_VIEW_FACING, Marker.ARROW, Marker.LINE_STRIP):
            self.assertIn(t, types)
        self.assertEqual(ma.markers[0].action, Marker.DELETEALL)
        labels = [k.text for k in ma.markers if k.type == Marker.TEXT_VIEW_FACING]
        self.assertTrue(all("J=" in s and " R " in s for s in labels), labels)

    def test_2_aborted_goal_is_blacklisted(self):
        plan = self.plan.wait(lambda p: len(p.poses) >= 2 and
                              p.poses[-1].pose.position.x > 10.0, 20.0)
        self.assertIsNotNone(plan)
        st = ControllerStatus()
        st.header.stamp = rospy.Time.now()
        st.state = ControllerStatus.ABORTED
        st.plan_stamp = plan.header.stamp
        st.message = "test: blocked"
        self.status_pub.publish(st)
        new_plan = self.plan.wait(lambda p: p.header.stamp > plan.header.stamp, 10.0)
        self.assertIsNotNone(new_plan, "no new plan after ABORTED")
        self.assertLess(new_plan.poses[-1].pose.position.x, 6.0, "should go west now")
        fa = self.frontiers.wait(lambda m: any(f.blacklisted for f in m.frontiers), 10.0)
        self.assertIsNotNone(fa, "aborted frontier not marked blacklisted")
        black = [f for f in fa.frontiers if f.blacklisted]
        self.assertTrue(all(f.goal.position.x > 10.0 for f in black))
        self.assertNotIn(fa.selected_id, [f.id for f in black])
        # The frontier log names the reason of that switch.
        why = self.frontiers.wait_any(lambda m: m.plan_stamp == new_plan.header.stamp and
                                      m.goal_switch_reason == "blacklisted", 10.0)
        self.assertIsNotNone(why, "no FrontierArray with goal_switch_reason 'blacklisted'")
        # A status about an older plan (by plan_stamp) changes nothing: this
        # ABORTED names the first plan again, so the west goal is not blacklisted.
        stale = ControllerStatus()
        stale.header.stamp = rospy.Time.now()
        stale.state = ControllerStatus.ABORTED
        stale.plan_stamp = plan.header.stamp
        stale.message = "test: stale"
        self.status_pub.publish(stale)
        # REACHED on the current plan triggers an immediate replan (a new plan).
        st.header.stamp = rospy.Time.now()
        st.state = ControllerStatus.REACHED
        st.plan_stamp = new_plan.header.stamp
        st.message = ""
        self.status_pub.publish(st)
        after = self.plan.wait(lambda p: p.header.stamp > new_plan.header.stamp, 10.0)
        self.assertIsNotNone(after, "no new plan after REACHED")
        fa = self.frontiers.wait(lambda m: m.plan_stamp == after.header.stamp, 10.0)
        self.assertIsNotNone(fa, "no FrontierArray naming the plan after REACHED")
        self.assertTrue(all(f.goal.position.x > 10.0 for f in fa.frontiers if f.blacklisted),
                        "a status naming an old plan must not blacklist the current goal")

    def test_3_exploration_finished(self):
        self.map_pub.publish(corridor(closed=True))
        fa = self.frontiers.wait(lambda m: m.exploration_finished, 15.0)
        self.assertIsNotNone(fa, "exploration_finished never published")
        self.assertEqual(fa.selected_id, -1)
        self.assertEqual(len(fa.frontiers), 0)
        if rospy.get_param("frontier_planner/return_to_start", False):
            home = self.plan.wait(lambda p: len(p.poses) >= 1 and
                                  abs(p.poses[-1].pose.position.x - 7.5) < 0.1 and
                                  abs(p.poses[-1].pose.position.y - 4.0) < 0.1, 10.0)
            self.assertIsNotNone(home, "return_to_start: no plan back to the start")

    def test_4_unknown_scorer_fails_with_the_list(self):
        env = dict(os.environ)
        proc = subprocess.run(
            ["rosrun", "go2_frontier", "frontier_planner_node", "__name:=bad_planner",
             "_scorer:=go2_frontier/NoSuchScorer"],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30, env=env)
        out = proc.stdout.decode(errors="replace")
        self.assertNotEqual(proc.returncode, 0, out)
        self.assertIn("NoSuchScorer", out)
        self.assertIn("go2_frontier/SituationAwareScorer", out)
        self.assertIn("available", out)


if __name__ == "__main__":
    rospy.init_node("test_frontier_planner")
    rostest.rosrun("go2_frontier", "frontier_planner_nodelet", FrontierPlannerTest)
