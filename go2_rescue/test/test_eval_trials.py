"""Trial list and seed derivation of the evaluator (paired design)."""
import os
import tempfile
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
import evalfix  # noqa: E402,F401

from go2_rescue_eval import trials as T


def scen(name, path="/nonexistent/%s.yaml"):
    return T.Scenario(name=name, path=path % name, arg=name)


class Seeds(unittest.TestCase):
    def test_same_start_for_every_method_of_a_run(self):
        ts = T.build_trials([scen("s1"), scen("s2")], T.base_variants(["sa", "ig", "nf", "ra"]), 5)
        for s in ("s1", "s2"):
            for k in range(5):
                group = [t for t in ts if t.scenario.name == s and t.run == k]
                self.assertEqual(len(group), 4)
                self.assertEqual(len({t.spawn_seed for t in group}), 1)
                self.assertEqual(len({t.seed for t in group}), 1)

    def test_different_across_runs_scenarios_and_purposes(self):
        spawn = [T.spawn_seed("s1", k) for k in range(200)]
        self.assertEqual(len(set(spawn)), 200)
        self.assertNotEqual(T.spawn_seed("s1", 3), T.spawn_seed("s2", 3))
        self.assertNotEqual(T.spawn_seed("s1", 3), T.noise_seed("s1", 3))
        self.assertTrue(all(0 <= s < 1000000 for s in spawn))

    def test_stable_across_machines(self):
        # sha256("go2_rescue/spawn/s1/0")[:8] mod 1e6: a fixed number, not Python's salted hash()
        import hashlib
        d = hashlib.sha256(b"go2_rescue/spawn/s1/0").digest()
        self.assertEqual(T.spawn_seed("s1", 0), int.from_bytes(d[:8], "big") % 1000000)
        self.assertEqual(T.spawn_seed("s1", 0), T.spawn_seed("s1", 0))

    def test_ablation_shares_the_seeds_of_sa(self):
        ts = T.build_trials([scen("s2")], T.base_variants(["sa"]) + T.ablation_variants(), 3)
        self.assertEqual(len(ts), 3 * 6)
        for k in range(3):
            self.assertEqual(len({t.spawn_seed for t in ts if t.run == k}), 1)
        labels = sorted({t.variant.label for t in ts})
        self.assertEqual(labels, sorted(["sa", "sa-w_info0", "sa-w_observation0", "sa-w_rescue0",
                                         "sa-w_terrain0", "sa-w_distance0"]))
        v = [t for t in ts if t.variant.label == "sa-w_rescue0"][0]
        self.assertEqual(v.method, "sa")
        self.assertEqual(v.overrides, (("planner/SituationAwareScorer/w_rescue", "0"),))

    def test_first_run_offsets_the_seeds(self):
        a = T.build_trials([scen("s1")], T.base_variants(["sa"]), 4)
        b = T.build_trials([scen("s1")], T.base_variants(["sa"]), 2, first_run=2)
        self.assertEqual([t.spawn_seed for t in a[2:]], [t.spawn_seed for t in b])


class TrialList(unittest.TestCase):
    def test_ids_unique_and_run_major(self):
        ts = T.build_trials([scen("s1"), scen("s2")], T.base_variants(["sa", "ig"]), 2)
        ids = [t.trial_id for t in ts]
        self.assertEqual(len(set(ids)), len(ids))
        self.assertEqual(ids[:4], ["s1.sa.r00", "s1.ig.r00", "s2.sa.r00", "s2.ig.r00"])

    def test_duplicates_rejected(self):
        with self.assertRaises(ValueError):
            T.build_trials([scen("s1"), scen("s1")], T.base_variants(["sa"]), 1)
        with self.assertRaises(ValueError):
            T.build_trials([scen("s1")], T.base_variants(["sa", "sa"]), 1)

    def test_global_sets_follow_the_variant(self):
        ts = T.build_trials([scen("s1")], T.ablation_variants()[:1], 1, T.parse_sets(["a/b=1"]))
        self.assertEqual(ts[0].overrides, (("planner/SituationAwareScorer/w_info", "0"), ("a/b", "1")))

    def test_parse_sets(self):
        self.assertEqual(T.parse_sets(["k=v=w"]), (("k", "v=w"),))
        for bad in ("novalue", "=x"):
            with self.assertRaises(ValueError):
                T.parse_sets([bad])


class Resolve(unittest.TestCase):
    def test_shipped_and_file(self):
        s1 = T.resolve_scenario("s1")
        self.assertEqual(s1.name, "s1")
        self.assertTrue(s1.path.endswith(os.path.join("scenarios", "s1.yaml")))
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("name: gen_hard_7\nseed: 1\n")
        try:
            self.assertEqual(T.resolve_scenario(f.name).name, "gen_hard_7")
        finally:
            os.remove(f.name)

    def test_errors_name_the_problem(self):
        with self.assertRaisesRegex(ValueError, "no such file"):
            T.resolve_scenario("/nonexistent/x.yaml")
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("seed: 1\n")
        try:
            with self.assertRaisesRegex(ValueError, "name"):
                T.resolve_scenario(f.name)
        finally:
            os.remove(f.name)


if __name__ == "__main__":
    unittest.main()
