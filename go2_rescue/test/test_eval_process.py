"""The evaluator's process handling on a fake runner (test/fake_mission_runner): wall-clock
kill of a hang, truncated results, crashes, bad input, one retry, resume, Ctrl-C, outputs."""
import csv
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
import evalfix  # noqa: E402
from evalfix import EVALUATE, FAKE_RUNNER, PYTHON

from go2_rescue_eval import execution as E
from go2_rescue_eval import trials as T


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie has exited: it only waits for its parent to collect it
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except OSError:
        return False


def logged(log):
    if not os.path.exists(log):
        return []
    with open(log) as f:
        return [ln.split() for ln in f if ln.strip()]


class Executor(unittest.TestCase):
    def setUp(self):
        self.out = tempfile.mkdtemp()
        self.log = os.path.join(self.out, "calls.log")
        self.scen = T.resolve_scenario("s1")
        env = dict(os.environ, FAKE_RUNNER_LOG=self.log)
        self.ex = E.TrialExecutor(runner_exe=FAKE_RUNNER, timeout_s=3.0, retries=1, budget_s=50, env=env)

    def tearDown(self):
        shutil.rmtree(self.out)

    def trial(self, method):
        return T.build_trials([self.scen], T.base_variants([method]), 1)[0]

    def test_valid_result(self):
        o = self.ex.run(self.trial("sa"), self.out)
        self.assertEqual(o.status, "done")
        self.assertEqual(len(o.attempts), 1)
        self.assertEqual(o.result["method"], "sa")
        self.assertEqual(o.result["budget_s"], 50)

    def test_hang_is_killed_at_the_limit_and_retried_once(self):
        t0 = time.monotonic()
        o = self.ex.run(self.trial("hang"), self.out)
        wall = time.monotonic() - t0
        self.assertEqual(o.status, "infra")
        self.assertEqual([a.kind for a in o.attempts], ["infra", "infra"])
        self.assertIn("wall-clock limit 3 s exceeded", o.reason)
        self.assertGreaterEqual(wall, 6.0)
        self.assertLess(wall, 30.0)
        calls = logged(self.log)
        self.assertEqual(len(calls), 2)
        for _, pid, _ in calls:
            self.assertFalse(alive(int(pid)), "hung runner %s still alive after the kill" % pid)
        hist = json.load(open(os.path.join(E.trial_dir(self.out, self.trial("hang")), "attempts.json")))
        self.assertEqual(len(hist), 2)

    def test_truncated_result_is_an_infrastructure_failure(self):
        o = self.ex.run(self.trial("truncated"), self.out)
        self.assertEqual(o.status, "infra")
        self.assertEqual(len(o.attempts), 2)
        self.assertIn("exit 0 but corrupt or truncated JSON", o.reason)

    def test_crash_reports_exit_code_and_stderr(self):
        o = self.ex.run(self.trial("crash"), self.out)
        self.assertEqual(o.status, "infra")
        self.assertEqual(o.reason, "exit code 3: segmentation fault (pretend)")

    def test_bad_input_is_not_retried(self):
        o = self.ex.run(self.trial("badinput"), self.out)
        self.assertEqual(o.status, "bad_input")
        self.assertEqual(len(o.attempts), 1)
        self.assertEqual(o.reason, "scenario: spawn too close to walls[2]")

    def test_retry_recovers_and_is_counted(self):
        o = self.ex.run(self.trial("flaky"), self.out)
        self.assertEqual(o.status, "done")
        self.assertEqual(o.infra_failures, 1)
        self.assertEqual([a.kind for a in o.attempts], ["infra", "ok"])

    def test_missing_runner(self):
        ex = E.TrialExecutor(runner_exe="/nonexistent/mission_runner", timeout_s=3.0)
        o = ex.run(self.trial("sa"), self.out)
        self.assertEqual(o.status, "infra")
        self.assertIn("cannot start /nonexistent/mission_runner", o.reason)

    def test_ros_runner_stops_a_lingering_launch_after_its_result(self):
        ex = E.TrialExecutor(runner="ros", runner_exe=os.path.join(evalfix.HERE, "fake_roslaunch"), timeout_s=60.0,
                             budget_s=50, env=dict(os.environ, FAKE_RUNNER_LOG=self.log))
        ex.result_grace_s = 1.0
        t0 = time.monotonic()
        o = ex.run(self.trial("sa"), self.out)
        self.assertEqual(o.status, "done", o.reason)
        self.assertLess(time.monotonic() - t0, 30.0)
        self.assertEqual(o.result["budget_s"], 50)
        for _, pid, _ in logged(self.log):
            self.assertFalse(alive(int(pid)))

    def test_private_ros_environment(self):
        t = self.trial("sa")
        argv, env = E.TrialExecutor(runner="ros").command(t, "/tmp/x")
        self.assertEqual(argv[:2], ["roslaunch", "-p"])
        port = int(argv[2])
        self.assertEqual(env["ROS_MASTER_URI"], "http://localhost:%d" % port)
        self.assertEqual(env["ROS_HOME"], "/tmp/x/ros_home")
        self.assertEqual(env["ROS_LOG_DIR"], "/tmp/x/ros_home/log")
        for a in ("output_dir:=/tmp/x", "lockstep:=true", "rtf:=0", "headless:=true",
                  "seed:=%d" % t.seed, "spawn_seed:=%d" % t.spawn_seed):
            self.assertIn(a, argv)
        argv2, env2 = E.TrialExecutor(runner="ros").command(t, "/tmp/y")
        self.assertNotEqual(env2["ROS_HOME"], env["ROS_HOME"])


class Cli(unittest.TestCase):
    """The evaluate command end to end on the fake runner."""

    def setUp(self):
        self.out = tempfile.mkdtemp()
        self.log = os.path.join(self.out, "..", os.path.basename(self.out) + ".calls.log")
        self.env = dict(os.environ, FAKE_RUNNER_LOG=self.log, PYTHONPATH=os.path.join(evalfix.PKG, "src")
                        + os.pathsep + os.environ.get("PYTHONPATH", ""))

    def tearDown(self):
        shutil.rmtree(self.out)
        if os.path.exists(self.log):
            os.remove(self.log)

    def argv(self, *extra, runs=2):
        return [PYTHON, EVALUATE, "--scenarios", "s1", "s2", "--runs", str(runs), "--jobs", "2",
                "--out", self.out, "--runner-exe", FAKE_RUNNER, "--budget-s", "60",
                "--trial-timeout-s", "20"] + list(extra)

    def run_cli(self, *extra, runs=2, env=None):
        return subprocess.run(self.argv(*extra, runs=runs), env=env or self.env, capture_output=True,
                              text=True, timeout=240)

    def test_full_run_outputs_and_resume(self):
        r = self.run_cli("--docs", os.path.join(self.out, "docs", "results.md"))
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertEqual(len(logged(self.log)), 16)
        for f in ("trials.csv", "summary.csv", "table.md", "table.tex", "study.json"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, f)), f)
        figs = os.listdir(os.path.join(self.out, "figures"))
        for name in ("completion_victims", "distributions", "trajectories_s1", "trajectories_s2",
                     "curves_s1", "curves_s2"):
            for ext in ("png", "pdf"):
                self.assertIn("%s.%s" % (name, ext), figs)
        rows = list(csv.DictReader(open(os.path.join(self.out, "trials.csv"))))
        self.assertEqual(len(rows), 16)
        self.assertTrue(all(r["status"] == "done" for r in rows))
        self.assertTrue(all(r["explored_m2_at_100s"] for r in rows))
        docs = open(os.path.join(self.out, "docs", "results.md")).read()
        self.assertIn("| s2 | ra |", docs)
        self.assertIn("Machine: %d CPUs" % os.cpu_count(), docs)
        self.assertIn("SituationAwareScorer:", docs)  # the weights, from methods.yaml
        self.assertIn("![curves_s1](results/", docs)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "docs", "results", os.path.basename(self.out),
                                                    "trajectories_s1.png")))
        # resume: nothing reruns
        r = self.run_cli()
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("16 with a valid result (skipped), 0 to run", r.stderr)
        self.assertEqual(len(logged(self.log)), 16)
        # a corrupt and a stale result are rerun, nothing else
        p1 = os.path.join(self.out, "trials", "s1.ig.r01", "result.json")
        with open(p1, "r+") as f:
            f.truncate(100)
        p2 = os.path.join(self.out, "trials", "s2.nf.r00", "result.json")
        d = json.load(open(p2))
        d["spawn_seed"] += 1
        json.dump(d, open(p2, "w"))
        r = self.run_cli()
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("14 with a valid result (skipped), 2 to run", r.stderr)
        calls = logged(self.log)[16:]
        self.assertEqual(sorted(os.path.basename(os.path.dirname(c[0])) for c in calls), ["s1.ig.r01", "s2.nf.r00"])
        # more runs later: only the new ones run
        r = self.run_cli(runs=3)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertEqual(len(logged(self.log)), 26)

    def test_results_of_another_code_version_are_stale(self):
        # make evaluate after a code change reused every old result (2026-12-23): a result
        # records the code version that wrote it, and only the runner's own version is resumed.
        env_a = dict(self.env, FAKE_RUNNER_VERSION="aaa1111")
        r = self.run_cli(runs=1, env=env_a)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertEqual(len(logged(self.log)), 8)
        r = self.run_cli(runs=1, env=env_a)
        self.assertIn("8 with a valid result (skipped), 0 to run", r.stderr)
        self.assertNotIn("stale", r.stderr)
        env_b = dict(self.env, FAKE_RUNNER_VERSION="bbb2222")
        r = self.run_cli("--reuse-any-version", runs=1, env=env_b)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("8 with a valid result (skipped), 0 to run", r.stderr)
        self.assertEqual(len(logged(self.log)), 8)
        r = self.run_cli(runs=1, env=env_b)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("8 result(s) written by other code versions (aaa1111: 8) are stale", r.stderr)
        self.assertIn("0 with a valid result (skipped), 8 to run", r.stderr)
        self.assertEqual(len(logged(self.log)), 16)
        versions = {json.load(open(os.path.join(self.out, "trials", d, "result.json")))["version"]
                    for d in os.listdir(os.path.join(self.out, "trials"))}
        self.assertEqual(versions, {"bbb2222"})
        # a single trial follows the same rule
        env_c = dict(self.env, FAKE_RUNNER_VERSION="ccc3333")
        r = subprocess.run(self.argv("--trial", "s1.sa.r00", runs=1), env=env_c, capture_output=True,
                           text=True, timeout=240)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertNotIn("skipped", r.stdout)
        self.assertEqual(len(logged(self.log)), 17)

    def test_ctrl_c_leaves_a_resumable_state(self):
        env = dict(self.env, FAKE_RUNNER_SLEEP_S="1.5")
        proc = subprocess.Popen(self.argv(runs=3), env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            done = [d for d in os.listdir(os.path.join(self.out, "trials"))] if os.path.isdir(
                os.path.join(self.out, "trials")) else []
            if sum(os.path.exists(os.path.join(self.out, "trials", d, "result.json")) for d in done) >= 2:
                break
            time.sleep(0.1)
        time.sleep(0.3)  # two new trials are now mid-run
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, 130, err[-2000:])
        self.assertIn("rerun the same command to resume", err)
        calls = logged(self.log)
        for _, pid, _ in calls:
            self.assertFalse(alive(int(pid)), "runner %s survived Ctrl-C" % pid)
        finished = {os.path.basename(os.path.dirname(c[0])) for c in calls
                    if os.path.exists(c[0])}
        self.assertGreaterEqual(len(finished), 2)
        self.assertLess(len(finished), 24)
        r = self.run_cli(runs=3)
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("%d with a valid result (skipped)" % len(finished), r.stderr)
        rerun = {os.path.basename(os.path.dirname(c[0])) for c in logged(self.log)[len(calls):]}
        self.assertFalse(rerun & finished, "finished trials were rerun")
        self.assertEqual(len(rerun) + len(finished), 24)

    def test_failures_are_reported_apart(self):
        r = self.run_cli("--methods", "sa", "crash", "badinput", "--retries", "1", runs=1)
        self.assertEqual(r.returncode, 1)
        rows = {r["trial_id"]: r for r in csv.DictReader(open(os.path.join(self.out, "trials.csv")))}
        self.assertEqual(rows["s1.crash.r00"]["status"], "infra")
        self.assertEqual(rows["s1.crash.r00"]["infra_failures"], "2")
        self.assertEqual(rows["s1.badinput.r00"]["status"], "bad_input")
        self.assertEqual(rows["s1.sa.r00"]["status"], "done")
        summary = list(csv.DictReader(open(os.path.join(self.out, "summary.csv"))))
        crash = [s for s in summary if s["method"] == "crash"][0]
        self.assertEqual((crash["n"], crash["infra"], crash["planned"]), ("0", "1", "1"))

    def test_list_and_single_trial(self):
        r = self.run_cli("--list-trials", "--ablate", runs=2)
        ids = r.stdout.split()
        self.assertEqual(len(ids), 2 * 2 * 6)
        self.assertIn("s2.sa-w_rescue0.r01", ids)
        r = self.run_cli("--trial", "s2.sa-w_rescue0.r01", "--ablate")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("s2.sa-w_rescue0.r01: done", r.stdout)
        calls = logged(self.log)
        self.assertEqual(len(calls), 1)
        doc = json.load(open(os.path.join(self.out, "trials", "s2.sa-w_rescue0.r01", "result.json")))
        self.assertEqual(doc["params"]["sets"], ["planner/SituationAwareScorer/w_rescue=0"])
        r = self.run_cli("--trial", "nope")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown trial id nope", r.stderr)

    def test_sigterm_stops_a_single_trial_and_its_runner(self):
        proc = subprocess.Popen(self.argv("--methods", "hang", "--trial", "s1.hang.r00", runs=1), env=self.env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not logged(self.log):
            time.sleep(0.1)
        calls = logged(self.log)
        self.assertEqual(len(calls), 1)
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=30)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("s1.hang.r00: interrupted", out)
        self.assertFalse(alive(int(calls[0][1])), "runner survived SIGTERM of evaluate --trial")
        self.assertEqual(len(logged(self.log)), 1)  # an interruption is not retried

    def test_bad_arguments_exit_2_with_reason(self):
        r = self.run_cli("--scenarios", "/nonexistent.yaml")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no such file", r.stderr)
        r = self.run_cli("--set", "broken")
        self.assertEqual(r.returncode, 2)
        self.assertIn("expected key=value", r.stderr)


if __name__ == "__main__":
    unittest.main()
