"""End-to-end smoke test of the evaluator with the real in-process runner: 2 short trials
(S1, sa and ig, run 0, --budget-s 60), then the CSV, the tables and the figures.

Not in CMakeLists.txt until mission_runner exists (the lead enables it). It never passes
silently: without mission_runner it fails with the evaluator's one-line reason.
Run by hand: source devel/setup.bash; nosetests3 -v go2_rescue/test/test_eval_smoke.py
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
from evalfix import EVALUATE, PYTHON  # noqa: E402

BUDGET_S = os.environ.get("GO2_SMOKE_BUDGET_S", "60")


class Smoke(unittest.TestCase):
    def setUp(self):
        self.out = tempfile.mkdtemp(prefix="go2_eval_smoke_")

    def tearDown(self):
        shutil.rmtree(self.out, ignore_errors=True)

    def test_two_real_trials(self):
        docs = os.path.join(self.out, "docs", "results.md")
        argv = [PYTHON, EVALUATE, "--scenarios", "s1", "--methods", "sa", "ig", "--runs", "1", "--jobs", "2",
                "--budget-s", BUDGET_S, "--trial-timeout-s", "900", "--out", self.out, "--docs", docs]
        r = subprocess.run(argv, capture_output=True, text=True, timeout=1900)
        self.assertNotEqual(r.returncode, 2, "evaluate refused to start: %s" % r.stderr.strip()[-1000:])
        self.assertEqual(r.returncode, 0, "evaluate failed (exit %d):\n%s" % (r.returncode, r.stderr[-3000:]))
        with open(os.path.join(self.out, "trials.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(sorted(row["trial_id"] for row in rows), ["s1.ig.r00", "s1.sa.r00"])
        for row in rows:
            self.assertEqual(row["status"], "done", row)
            self.assertIn(row["outcome"], ("COMPLETED", "TIMED_OUT", "EXPLORED", "FAILED"))
            self.assertLessEqual(float(row["mission_time_s"]), float(BUDGET_S) + 1.0)
        # paired design: both methods started from the same perturbed pose
        self.assertEqual(rows[0]["spawn_seed"], rows[1]["spawn_seed"])
        self.assertEqual((rows[0]["start_x"], rows[0]["start_y"]), (rows[1]["start_x"], rows[1]["start_y"]))
        for f in ("summary.csv", "table.md", "table.tex", "study.json"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, f)), 0, f)
        figs = os.listdir(os.path.join(self.out, "figures"))
        for name in ("completion_victims", "distributions", "trajectories_s1"):
            self.assertIn(name + ".png", figs)
            self.assertIn(name + ".pdf", figs)
        with open(docs) as f:
            text = f.read()
        self.assertIn("| s1 | sa |", text)
        self.assertIn("| s1 | ig |", text)


if __name__ == "__main__":
    unittest.main()
