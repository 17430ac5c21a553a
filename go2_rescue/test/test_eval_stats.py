"""Statistics of the evaluator against hand-computed values and scipy references."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
import evalfix  # noqa: E402,F401
import numpy as np
from scipy import stats as sps

from go2_rescue_eval import stats


class Wilson(unittest.TestCase):
    def test_zero_successes_hand_value(self):
        # k = 0: lower 0, upper z^2 / (n + z^2)
        lo, hi = stats.wilson(0, 20)
        z2 = stats.Z95 ** 2
        self.assertEqual(lo, 0.0)
        self.assertAlmostEqual(hi, z2 / (20 + z2), places=12)
        self.assertAlmostEqual(hi, 0.16113, places=5)

    def test_half_is_symmetric_and_known(self):
        lo, hi = stats.wilson(10, 20)
        self.assertAlmostEqual(lo + hi, 1.0, places=12)
        self.assertAlmostEqual(lo, 0.299298, places=5)  # published Wilson interval for 10/20

    def test_all_successes_mirror_zero(self):
        lo0, hi0 = stats.wilson(0, 7)
        lo1, hi1 = stats.wilson(7, 7)
        self.assertAlmostEqual(lo1, 1 - hi0, places=12)
        self.assertEqual(hi1, 1.0)

    def test_matches_the_closed_form_for_many_cases(self):
        z = stats.Z95
        for n in (1, 3, 20, 100):
            for k in range(n + 1):
                p = k / n
                c = (2 * n * p + z * z) / (2 * (n + z * z))
                h = z * math.sqrt(z * z + 4 * n * p * (1 - p)) / (2 * (n + z * z))
                lo, hi = stats.wilson(k, n)
                self.assertAlmostEqual(lo, max(0.0, c - h), places=12)
                self.assertAlmostEqual(hi, min(1.0, c + h), places=12)

    def test_empty_and_invalid(self):
        self.assertTrue(all(math.isnan(v) for v in stats.wilson(0, 0)))
        with self.assertRaises(ValueError):
            stats.wilson(5, 4)


class Bootstrap(unittest.TestCase):
    def test_seeded_and_reproducible(self):
        x = [3.0, 7.0, 1.0, 9.0, 4.0, 6.0]
        self.assertEqual(stats.bootstrap_mean_ci(x), stats.bootstrap_mean_ci(x))
        self.assertNotEqual(stats.bootstrap_mean_ci(x, seed=1), stats.bootstrap_mean_ci(x, seed=2))

    def test_contains_mean_and_within_range(self):
        x = list(np.random.default_rng(5).normal(100, 10, 20))
        lo, hi = stats.bootstrap_mean_ci(x)
        self.assertLess(lo, np.mean(x))
        self.assertGreater(hi, np.mean(x))
        self.assertGreaterEqual(lo, min(x))
        self.assertLessEqual(hi, max(x))

    def test_width_close_to_normal_theory(self):
        # mean of n = 200 draws: percentile bootstrap half-width ~ 1.96 s / sqrt(n)
        x = np.random.default_rng(7).normal(0, 1, 200)
        lo, hi = stats.bootstrap_mean_ci(x, resamples=20000)
        expected = 2 * 1.96 * np.std(x, ddof=0) / math.sqrt(200)
        self.assertAlmostEqual((hi - lo) / expected, 1.0, delta=0.08)

    def test_degenerate(self):
        self.assertEqual(stats.bootstrap_mean_ci([4.0]), (4.0, 4.0))
        self.assertEqual(stats.bootstrap_mean_ci([2.5, 2.5, 2.5]), (2.5, 2.5))
        self.assertTrue(all(math.isnan(v) for v in stats.bootstrap_mean_ci([])))
        self.assertTrue(all(math.isnan(v) for v in stats.bootstrap_mean_ci([None, float("nan")])))

    def test_refuses_too_few_resamples(self):
        with self.assertRaises(ValueError):
            stats.bootstrap_mean_ci([1.0, 2.0], resamples=500)


class McNemar(unittest.TestCase):
    def test_hand_values(self):
        # 5 discordant pairs all one way: p = 2 * (1/2)^5
        p, b, c = stats.mcnemar_exact([True] * 5 + [True] * 3, [False] * 5 + [True] * 3)
        self.assertEqual((b, c), (5, 0))
        self.assertAlmostEqual(p, 0.0625, places=12)
        # b = 1, c = 9: p = 2 * (C(10,0) + C(10,1)) / 2^10 = 22/1024
        ref = [True] + [False] * 9
        oth = [False] + [True] * 9
        p, b, c = stats.mcnemar_exact(ref, oth)
        self.assertEqual((b, c), (1, 9))
        self.assertAlmostEqual(p, 22 / 1024, places=12)

    def test_balanced_and_none(self):
        self.assertEqual(stats.mcnemar_exact([True, False], [False, True])[0], 1.0)
        self.assertEqual(stats.mcnemar_exact([True, True, False], [True, True, False]), (1.0, 0, 0))

    def test_matches_scipy_binomtest(self):
        for b, c in ((0, 3), (2, 7), (6, 6), (12, 4), (1, 30)):
            ref = [True] * b + [False] * c
            oth = [False] * b + [True] * c
            self.assertAlmostEqual(stats.mcnemar_exact(ref, oth)[0], sps.binomtest(b, b + c, 0.5).pvalue, places=10)

    def test_length_mismatch(self):
        with self.assertRaises(ValueError):
            stats.mcnemar_exact([True], [True, False])


class Wilcoxon(unittest.TestCase):
    def test_hand_value_all_one_sign(self):
        # 5 differences, all positive, distinct ranks: exact two-sided p = 2 / 2^5
        p, n = stats.wilcoxon_paired([11, 12, 13, 14, 15], [10, 10, 10, 10, 10])
        self.assertEqual(n, 5)
        self.assertAlmostEqual(p, 0.0625, places=12)

    def test_hand_value_mixed(self):
        # d = 1, 2, -3, 4, 5: W- = 3; P(W <= 3) = 5/32 (subsets of {1..5} summing <= 3: {}, 1, 2, 3, 12)
        p, _ = stats.wilcoxon_paired([2, 3, 0, 5, 6], [1, 1, 3, 1, 1])
        self.assertAlmostEqual(p, 2 * 5 / 32, places=12)

    def test_zeros_dropped_and_undefined_pairs_skipped(self):
        a = [10, 20, 30, None, 40, 50, float("nan"), 60]
        b = [10, 21, 28, 5, 45, 41, 7, 66]
        p, n = stats.wilcoxon_paired(a, b)
        self.assertEqual(n, 6)  # pairs where both defined (the zero difference counts as a pair)
        ref = sps.wilcoxon([1, -2, 5, -9, 6], method="exact").pvalue  # the non-zero differences, b - a
        self.assertAlmostEqual(p, ref, places=12)

    def test_matches_scipy_on_random_data(self):
        rng = np.random.default_rng(3)
        for n in (8, 20, 60):
            x = rng.normal(400, 60, n)
            y = x + rng.normal(15, 40, n)
            p, m = stats.wilcoxon_paired(list(x), list(y))
            self.assertEqual(m, n)
            self.assertAlmostEqual(p, sps.wilcoxon(x, y).pvalue, places=10)

    def test_degenerate(self):
        self.assertEqual(stats.wilcoxon_paired([5, 6], [5, 6]), (1.0, 2))
        p, n = stats.wilcoxon_paired([None, 1], [2, None])
        self.assertTrue(math.isnan(p))
        self.assertEqual(n, 0)


if __name__ == "__main__":
    unittest.main()
