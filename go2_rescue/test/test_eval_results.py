"""Result-file validation, curves and bundle discovery of the evaluator."""
import json
import os
import shutil
import tempfile
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
import evalfix  # noqa: E402,F401
from evalfix import valid_result

from go2_rescue_eval import results as R
from go2_rescue_eval import trials as T


class Files(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.path = os.path.join(self.dir, "result.json")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, doc=None, raw=None):
        with open(self.path, "w") as f:
            f.write(raw if raw is not None else json.dumps(doc))

    def bad(self, pattern, **kw):
        self.write(**kw)
        with self.assertRaisesRegex(R.InvalidResult, pattern):
            R.load(self.path)

    def test_valid(self):
        self.write(valid_result())
        self.assertEqual(R.load(self.path)["outcome"], "COMPLETED")
        self.write(valid_result(first_victim_time_s=None, outcome="TIMED_OUT", victims_confirmed=0))
        self.assertIsNone(R.load(self.path)["first_victim_time_s"])

    def test_corrupt_variants(self):
        full = json.dumps(valid_result())
        self.bad("truncated", raw=full[: len(full) // 2])
        self.bad("truncated", raw="")
        os.remove(self.path)
        with self.assertRaisesRegex(R.InvalidResult, "no result file"):
            R.load(self.path)
        self.bad("schema", doc=valid_result(schema="go2_rescue/mission_result/0"))
        self.bad("complete", doc=valid_result(complete=False))
        d = valid_result()
        del d["complete"]
        self.bad("complete", doc=d)
        d = valid_result()
        del d["path_length_m"]
        self.bad("missing key path_length_m", doc=d)
        self.bad("mission_time_s has the wrong type", doc=valid_result(mission_time_s="12"))
        self.bad("seed has the wrong type", doc=valid_result(seed=True))
        self.bad("outcome", doc=valid_result(outcome="WON"))
        self.bad("victims_confirmed", doc=valid_result(victims_confirmed=3))
        self.bad("not a JSON object", raw="[1, 2]")

    def test_curves(self):
        c = {"t": [0.0, 1.0, 2.0], "explored_m2": [0.0, 3.0, 5.0], "covered_m2": [0, 1, 2],
             "path_m": [0, 0.4, 0.9], "victims": [0, 0, 1]}
        self.write(valid_result(curves=c))
        doc = R.load(self.path)
        self.assertEqual(R.curve_value_at(doc["curves"], "explored_m2", 1.5), 3.0)
        self.assertEqual(R.curve_value_at(doc["curves"], "explored_m2", 100), 5.0)  # held after the end
        self.assertIsNone(R.curve_value_at(None, "explored_m2", 100))
        bad = dict(c, victims=[0, 1])
        self.bad("curves.victims", doc=valid_result(curves=bad))
        self.bad("curves", doc=valid_result(curves=[1, 2]))

    def test_trial_match_and_study_valid(self):
        s = T.Scenario("s1", "/x/s1.yaml", "s1")
        trial = T.Trial(s, T.Variant("sa", "sa"), 0, seed=11, spawn_seed=22)
        self.write(valid_result())
        self.assertEqual(R.load_for_trial(self.path, trial)["seed"], 11)
        self.write(valid_result(spawn_seed=23))
        with self.assertRaisesRegex(R.InvalidResult, "spawn_seed"):
            R.load_for_trial(self.path, trial)
        self.write(valid_result(study_valid=False))
        with self.assertRaisesRegex(R.InvalidResult, "study_valid"):
            R.load_for_trial(self.path, trial)

    def test_bundle(self):
        self.write(valid_result())
        self.assertIsNone(R.bundle_path(self.path))
        os.makedirs(os.path.join(self.dir, "bundle"))
        self.assertEqual(R.bundle_path(self.path), os.path.join(self.dir, "bundle"))
        os.makedirs(os.path.join(self.dir, "evidence"))
        self.assertEqual(R.bundle_path(self.path, {"bundle": "evidence"}), os.path.join(self.dir, "evidence"))
        self.assertIsNone(R.bundle_path(self.path, {"bundle": "missing"}))


if __name__ == "__main__":
    unittest.main()
