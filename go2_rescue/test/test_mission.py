#!/usr/bin/python3
"""End-to-end missions of the ROS graph (go2_rescue mission.launch, lockstep, rtf 0): each
test starts its own roslaunch on its own master port and checks the result file."""
import json
import os
import random
import shutil
import signal
import socket
import subprocess
import tempfile
import time
import unittest

PKG = subprocess.run(["rospack", "find", "go2_rescue"], capture_output=True, text=True).stdout.strip()
S1 = os.path.join(PKG, "scenarios", "s1.yaml")


def free_port():
    while True:
        port = random.randint(20000, 45000)
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
                return port
            except OSError:
                pass


class Mission:
    """One roslaunch of mission.launch on a private master; `wait()` returns its exit code."""

    def __init__(self, scenario=S1, method="nf", seed=1, budget_s=-1, extra=()):
        self.dir = tempfile.mkdtemp(prefix="go2_mission_")
        self.port = free_port()
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.port,
                        ROS_HOME=os.path.join(self.dir, "ros_home"), ROS_LOG_DIR=os.path.join(self.dir, "log"))
        self.log_path = os.path.join(self.dir, "launch.log")
        self.log = open(self.log_path, "w")
        cmd = ["roslaunch", "-p", str(self.port), "--skip-log-check", "go2_rescue", "mission.launch",
               "scenario:=" + scenario, "method:=" + method, "seed:=%d" % seed, "budget_s:=%g" % budget_s,
               "headless:=true", "lockstep:=true", "rtf:=0", "output_dir:=" + self.dir] + list(extra)
        self.proc = subprocess.Popen(cmd, stdout=self.log, stderr=subprocess.STDOUT, env=self.env,
                                     start_new_session=True)

    def wait(self, timeout_s):
        try:
            return self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            os.killpg(self.proc.pid, signal.SIGINT)
            self.proc.wait(timeout=30)
            raise AssertionError("mission did not end within %.0f s wall; log %s:\n%s"
                                 % (timeout_s, self.log_path, self.tail()))

    def tail(self, n=30):
        self.log.flush()
        with open(self.log_path) as f:
            return "".join(f.readlines()[-n:])

    def result(self):
        path = os.path.join(self.dir, "result.json")
        if not os.path.exists(path):
            raise AssertionError("no result file; log:\n" + self.tail())
        with open(path) as f:
            return json.load(f)

    def close(self):
        self.log.close()
        shutil.rmtree(self.dir, ignore_errors=True)


class TestMission(unittest.TestCase):
    def run_mission(self, timeout_s=400, **kw):
        m = Mission(**kw)
        self.addCleanup(m.close)
        rc = m.wait(timeout_s)
        return m, rc

    def test_s1_nf_completes_and_writes_a_result(self):
        m, _ = self.run_mission(method="nf", seed=1)
        r = m.result()
        self.assertEqual(r["schema"], "go2_rescue/mission_result/1")
        self.assertTrue(r["complete"])
        self.assertEqual(r["runner"], "ros")
        self.assertEqual(r["outcome"], "COMPLETED", r["reason"] + "\n" + m.tail())
        self.assertEqual(r["victims_confirmed"], r["victims_total"])
        self.assertEqual(r["false_confirmations"], 0)
        self.assertGreater(r["path_length_m"], 1.0)
        self.assertIsNotNone(r["first_victim_time_s"])

    def test_short_budget_times_out_with_a_result(self):
        m, _ = self.run_mission(method="sa", budget_s=15)
        r = m.result()
        self.assertEqual(r["outcome"], "TIMED_OUT", r["reason"])
        self.assertAlmostEqual(r["mission_time_s"], 15.0, delta=0.1)

    def test_same_seed_twice_gives_identical_results(self):
        # Both at once: they compete for the cores, so each graph meets other delivery
        # orders and start-up timings (a race in the protocol shows up as a difference).
        # 30 s: S1 sa seed 3 completes at 38.6 s (since walking while turning, 2d1e45c).
        runs = [Mission(method="sa", seed=3, budget_s=30) for _ in range(2)]
        results = []
        for m in runs:
            self.addCleanup(m.close)
        for m in runs:
            m.wait(600)
            r = m.result()
            for k in ("wall_time_s",):
                r.pop(k, None)
            results.append(r)
        self.assertEqual(results[0]["outcome"], "TIMED_OUT")
        self.assertGreater(results[0]["path_length_m"], 2.0)
        self.assertEqual(json.dumps(results[0], sort_keys=True), json.dumps(results[1], sort_keys=True))

    def test_in_process_runner_gives_the_graphs_result(self):
        # The in-process runner (the study's fast path) and the ROS graph in lockstep run the
        # same mission bit for bit: the same result file but for the runner's name and the
        # wall time (both at once, so the graph meets a loaded machine).
        m = Mission(method="sa", seed=3, budget_s=30)
        self.addCleanup(m.close)
        out = os.path.join(m.dir, "inprocess.json")
        runner = subprocess.run(["rosrun", "go2_rescue", "mission_runner", "--scenario", S1,
                                 "--method", "sa", "--seed", "3", "--budget-s", "30",
                                 "--out", out], capture_output=True, text=True, timeout=600)
        self.assertEqual(runner.returncode, 0, runner.stderr[-2000:])
        m.wait(600)
        graph = m.result()
        with open(out) as f:
            inproc = json.load(f)
        self.assertEqual(graph["runner"], "ros")
        self.assertEqual(inproc["runner"], "inprocess")
        self.assertEqual(graph["outcome"], "TIMED_OUT")
        self.assertGreater(graph["path_length_m"], 2.0)
        self.assertIn("bundle", graph)  # the graph's failure bundle; the runner writes none
        for r in (graph, inproc):
            for k in ("wall_time_s", "runner", "bundle"):
                r.pop(k, None)
        differing = sorted(k for k in set(graph) | set(inproc) if graph.get(k) != inproc.get(k))
        self.assertEqual(differing, [], "fields that differ between the graph and the runner")

    def test_killing_the_planner_fails_the_mission_naming_it(self):
        m = Mission(method="sa", budget_s=300)
        self.addCleanup(m.close)
        deadline = time.time() + 120
        while time.time() < deadline:
            out = subprocess.run(["rostopic", "echo", "-n", "1", "mission/status/elapsed_s"], env=m.env,
                                 capture_output=True, text=True, timeout=60).stdout
            try:
                if float(out.split()[0]) > 3.0:
                    break
            except (ValueError, IndexError):
                pass
        subprocess.run(["rosnode", "kill", "/planner"], env=m.env, capture_output=True, timeout=30)
        m.wait(120)
        r = m.result()
        self.assertEqual(r["outcome"], "FAILED", r["reason"])
        self.assertIn("planner", r["reason"])

    def test_malformed_scenario_is_rejected_before_any_node_starts(self):
        bad = os.path.join(tempfile.mkdtemp(), "bad.yaml")
        with open(S1) as f:
            text = f.read()
        with open(bad, "w") as f:
            f.write(text.replace("time_budget_s:", "time_budget_s: -5\n_unused:", 1))
        m, rc = self.run_mission(scenario=bad, timeout_s=60)
        self.assertNotEqual(rc, 0)
        log = m.tail(60)
        self.assertIn(bad, log)
        self.assertIn("time_budget_s", log)
        self.assertNotIn("process[", log)  # roslaunch started no node
        self.assertFalse(os.path.exists(os.path.join(m.dir, "result.json")))

    def test_unknown_method_is_rejected_with_the_available_scorers(self):
        m, rc = self.run_mission(method="best_method", timeout_s=60)
        self.assertNotEqual(rc, 0)
        log = m.tail(60)
        self.assertIn("best_method", log)
        self.assertIn("go2_frontier/SituationAwareScorer", log)
        self.assertNotIn("process[", log)


if __name__ == "__main__":
    unittest.main()
