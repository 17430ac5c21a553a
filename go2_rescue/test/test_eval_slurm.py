"""--backend slurm on a real one-node Slurm cluster (scripts/slurm_local_cluster.sh: Debian's
munge, slurmctld, slurmd started directly). Fails, with the reason, when the cluster cannot
start. The trials use the fake runner: this tests the job array and the collection."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
import evalfix  # noqa: E402
from evalfix import EVALUATE, FAKE_RUNNER, PYTHON  # noqa: E402

CLUSTER = os.path.join(os.path.dirname(evalfix.PKG), "scripts", "slurm_local_cluster.sh")


class SlurmBackend(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="go2_slurm_")
        r = subprocess.run(["bash", CLUSTER, "start", os.path.join(cls.dir, "cluster")], capture_output=True,
                           text=True, timeout=120)
        cls.start_error = None if r.returncode == 0 else (
            "the local Slurm cluster did not start (exit %d):\n%s%s" % (r.returncode, r.stdout, r.stderr))
        cls.env = dict(os.environ, SLURM_CONF=os.path.join(cls.dir, "cluster", "slurm.conf"),
                       FAKE_RUNNER_LOG=os.path.join(cls.dir, "calls.log"),
                       PYTHONPATH=os.path.join(evalfix.PKG, "src") + os.pathsep + os.environ.get("PYTHONPATH", ""))

    @classmethod
    def tearDownClass(cls):
        subprocess.run(["bash", CLUSTER, "stop", os.path.join(cls.dir, "cluster")], capture_output=True, timeout=60)
        shutil.rmtree(cls.dir, ignore_errors=True)

    def setUp(self):
        if self.start_error:
            self.fail(self.start_error)

    def test_job_array_runs_and_collects(self):
        out = os.path.join(self.dir, "study")
        argv = [PYTHON, EVALUATE, "--scenarios", "s1", "--methods", "sa", "ig", "crash", "--runs", "2",
                "--jobs", "2", "--out", out, "--runner-exe", FAKE_RUNNER, "--budget-s", "40",
                "--trial-timeout-s", "30", "--backend", "slurm", "--no-figures"]
        r = subprocess.run(argv, env=self.env, capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 1, r.stderr[-3000:])  # the two crash trials are infra failures
        self.assertIn("job array", r.stderr)
        with open(os.path.join(out, "trials.csv")) as f:
            rows = {row["trial_id"]: row for row in csv.DictReader(f)}
        self.assertEqual(len(rows), 6)
        for tid in ("s1.sa.r00", "s1.sa.r01", "s1.ig.r00", "s1.ig.r01"):
            self.assertEqual(rows[tid]["status"], "done", tid)
        self.assertEqual(rows["s1.crash.r00"]["status"], "infra")
        self.assertEqual(rows["s1.crash.r00"]["infra_failures"], "2")  # retried inside the task
        with open(self.env["FAKE_RUNNER_LOG"]) as f:
            calls = [ln.split() for ln in f if ln.strip()]
        self.assertEqual(len(calls), 4 + 2 * 2)
        self.assertTrue(all(c[2] != "-" for c in calls), "a trial ran outside Slurm: %s" % calls)
        logs = [n for n in os.listdir(os.path.join(out, "slurm")) if n.endswith(".out")]
        self.assertEqual(len(logs), 6)
        # a second submission has nothing left but the failed trials
        r = subprocess.run(argv, env=self.env, capture_output=True, text=True, timeout=300)
        self.assertEqual(len(open(self.env["FAKE_RUNNER_LOG"]).read().split("\n")) - 1, 8 + 4)


if __name__ == "__main__":
    unittest.main()
