"""Summary and table formatting of the evaluator on constructed trials (no runner)."""
import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # nosetests -P: no path adjustment
import evalfix  # noqa: E402,F401
from evalfix import valid_result

from go2_rescue_eval import analysis as A
from go2_rescue_eval import trials as T

S1 = T.Scenario("s1", "/x/s1.yaml", "s1")


def frame(spec):
    """spec: {method: [(completed, mission_time_s, path_m, first_s or None), ...]} for runs 0..n-1."""
    rows = []
    for m, runs in spec.items():
        for k, (ok, t, L, t1) in enumerate(runs):
            trial = T.Trial(S1, T.Variant(m, m), k, seed=k, spawn_seed=100 + k)
            doc = valid_result(method=m, seed=k, spawn_seed=100 + k, outcome="COMPLETED" if ok else "TIMED_OUT",
                               victims_confirmed=1 if t1 is not None else 0, first_victim_time_s=t1,
                               mission_time_s=float(t), path_length_m=float(L))
            rows.append(A.trial_row(trial, "done", doc))
    return A.trials_frame(rows)


SPEC = {
    "sa": [(True, 300, 50, 300), (True, 320, 52, 320), (True, 280, 48, 280), (False, 1000, 90, None)],
    "nf": [(False, 1000, 120, None), (True, 500, 70, 500), (False, 1000, 110, 700), (False, 1000, 100, None)],
}


class Summary(unittest.TestCase):
    def setUp(self):
        self.summary = A.summarise(frame(SPEC), resamples=2000)

    def test_counts_and_intervals(self):
        sa = self.summary[self.summary["method"] == "sa"].iloc[0]
        self.assertEqual((sa["completed"], sa["n"]), (3, 4))
        self.assertAlmostEqual(sa["mission_time_s_mean"], 475.0)
        self.assertAlmostEqual(sa["first_victim_time_s_mean"], 300.0)
        self.assertEqual(sa["first_victim_time_s_n"], 3)
        self.assertLess(sa["completion_lo"], 0.75)
        self.assertGreater(sa["completion_hi"], 0.75)

    def test_paired_tests_against_sa(self):
        nf = self.summary[self.summary["method"] == "nf"].iloc[0]
        # discordant: runs 0 and 2 sa only; run 1 both; run 3 neither -> b=2, c=0, p = 2 * 1/4
        self.assertEqual((nf["discordant_ref_only"], nf["discordant_other_only"]), (2, 0))
        self.assertAlmostEqual(nf["p_completion"], 0.5)
        # path: differences sa - nf = -70, -18, -62, -10: all one sign, n = 4 -> p = 2/16
        self.assertAlmostEqual(nf["p_path_length_m"], 0.125)
        # first victim defined in both only for runs 1 and 2
        self.assertEqual(nf["pairs_first_victim_time_s"], 2)
        self.assertTrue(math.isnan(self.summary[self.summary["method"] == "sa"].iloc[0]["p_completion"]))

    def test_ranking(self):
        self.assertEqual(A.ranking(self.summary)["s1"], [("sa", 1), ("nf", 2)])


class Tables(unittest.TestCase):
    def setUp(self):
        self.summary = A.summarise(frame(SPEC), resamples=2000)

    def test_markdown(self):
        md = A.markdown_table(self.summary)
        lines = md.strip().splitlines()
        self.assertEqual(len(lines), 4)  # header, rule, 2 rows
        sa, nf = lines[2], lines[3]
        self.assertIn("**3/4 (75 %)", sa)  # completion as k/n (%), best in bold
        self.assertIn("1/4 (25 %)", nf)
        self.assertNotIn("**1/4", nf)
        self.assertIn("| ref. |", sa)
        self.assertIn("| 0.500 |", nf)  # McNemar p
        self.assertIn("| 0.125 |", nf)  # Wilcoxon p on path length
        self.assertIn("**475 [", sa)  # mission time: lower is better
        self.assertIn("(n=3)", sa)  # first-victim mean over 3 of 4 runs

    def test_ties_are_all_bold(self):
        spec = {"sa": [(True, 300, 50, 300)], "ig": [(True, 300, 60, 300)]}
        md = A.markdown_table(A.summarise(frame(spec), resamples=2000))
        self.assertEqual(md.count("**1/1 (100 %)"), 2)

    def test_latex(self):
        tex = A.latex_table(self.summary)
        self.assertTrue(tex.startswith(r"\begin{tabular}"))
        self.assertIn(r"\textbf{3/4 (75 \%)", tex)
        self.assertIn(r"\end{tabular}", tex)
        body = [ln for ln in tex.splitlines() if ln.startswith("s1")]
        self.assertEqual(len(body), 2)
        self.assertTrue(all(ln.count(" & ") == len(A.HEADER) - 1 for ln in body))
        self.assertNotIn("–", tex)  # the en dash is written as --

    def test_p_format(self):
        self.assertEqual(A.fmt_p(0.0004), "<0.001")
        self.assertEqual(A.fmt_p(float("nan")), "–")
        self.assertEqual(A.fmt_p(0.04567), "0.046")


class Report(unittest.TestCase):
    def test_ranking_statement_comes_from_the_data(self):
        from go2_rescue_eval import report
        spec = {"sa": [(True, 300 + k, 50, 300 + k) for k in range(8)],
                "nf": [(k == 0, 600 + 3 * k, 80, 600) for k in range(8)]}
        df = frame(spec)
        summary = A.summarise(df, resamples=2000)
        text = "\n".join(report.comparison(summary, df, paper=True))
        self.assertIn("1. sa 8/8 (100 %), 2. nf 1/8 (12 %)", text)
        # 7 discordant pairs all for sa: p = 2/128; times all lower for sa: p = 2/256
        self.assertIn("completion (p 0.016, sa higher)", text)
        self.assertIn("mission time (p 0.008, sa lower on average)", text)
        self.assertIn("sa ranks first in 1 of 1 scenario(s) (s1)", text)
        self.assertNotIn("paper's shifts", "\n".join(report.comparison(summary, df, paper=False)))
        self.assertNotIn("The paper proposes", "\n".join(report.comparison(summary, df, paper=False)))

    def test_wall_time_leaves_out_sessions_of_other_code_versions(self):
        # make evaluate after a code change reruns every trial; the superseded session's
        # time is not this study's.
        from go2_rescue_eval import report
        df = frame({"sa": [(True, 300, 50, 300)] * 4, "nf": [(True, 500, 70, 500)] * 4})
        self.assertEqual(set(df["version"]), {"abc"})
        ses = [{"elapsed_s": 3600.0, "trials_run": 8, "jobs": 2, "backend": "local", "version": "old1"},
               {"elapsed_s": 60.0, "trials_run": 8, "jobs": 2, "backend": "local", "version": "abc"}]
        text = "\n".join(report.timing({"sessions": ses}, df))
        self.assertIn("- Wall time: 1 min 00 s for 8 trial runs in 1 evaluator session(s)", text)
        self.assertIn("not counted: 1 session(s) of other code versions, `old1`", text)
        legacy = [dict(s) for s in ses]
        for s in legacy:
            del s["version"]
        text = "\n".join(report.timing({"sessions": legacy}, df))
        self.assertIn("for 16 trial runs in 2 evaluator session(s)", text)
        self.assertIn("16 trial runs for 8 results", text)
        self.assertIn("the last session: 1 min 00 s for 8 trial runs", text)

    def test_pooled_rows_pair_within_scenarios(self):
        s2 = T.Scenario("s2", "/x/s2.yaml", "s2")
        rows = []
        for scen in (S1, s2):
            for m, ok in (("sa", True), ("nf", False)):
                for k in range(3):
                    t = T.Trial(scen, T.Variant(m, m), k, seed=k, spawn_seed=k)
                    d = valid_result(scenario=scen.name, method=m, seed=k, spawn_seed=k,
                                     outcome="COMPLETED" if ok else "TIMED_OUT")
                    rows.append(A.trial_row(t, "done", d))
        summary = A.summarise(A.trials_frame(rows), resamples=2000, pooled_label="all")
        nf_all = summary[(summary["scenario"] == "all") & (summary["method"] == "nf")].iloc[0]
        self.assertEqual((nf_all["n"], nf_all["pairs"], nf_all["discordant_ref_only"]), (6, 6, 6))
        self.assertAlmostEqual(nf_all["p_completion"], 2 / 64)


if __name__ == "__main__":
    unittest.main()
