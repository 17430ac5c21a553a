"""From result files to the per-trial table, the per-(scenario, method) summary with
intervals and paired tests against the reference method, and the Markdown/LaTeX tables."""
import math

import numpy as np
import pandas as pd

from . import results, stats

REFERENCE = "sa"
EXPLORED_AT_S = (100, 300)  # issue 14: area explored at fixed times, in the CSV
COUNTERS = ("falls", "collisions", "recoveries", "aborted_goals", "frontier_decisions", "goal_switches")
# metric column -> (label, unit, better: 'max' or 'min', test)
METRICS = {
    "completed": ("Completion", "", "max", "mcnemar"),
    "victims_confirmed": ("Victims", "", "max", None),
    "first_victim_time_s": ("First victim", "s", "min", "wilcoxon"),
    "mission_time_s": ("Mission time", "s", "min", "wilcoxon"),
    "path_length_m": ("Path length", "m", "min", "wilcoxon"),
}


def trial_row(trial, status, doc=None, rpath=None, attempts=()):
    row = {"trial_id": trial.trial_id, "scenario": trial.scenario.name, "method": trial.variant.label,
           "scorer_method": trial.method, "run": trial.run, "seed": trial.seed,
           "spawn_seed": trial.spawn_seed,
           "overrides": ";".join("%s=%s" % kv for kv in trial.overrides),
           "status": status, "infra_failures": sum(1 for a in attempts if a.kind == "infra"),
           "status_reason": next((a.reason for a in reversed(list(attempts)) if a.kind != "ok"), "")
           if status != "done" else ""}
    if doc is not None:
        row.update({
            "outcome": doc["outcome"], "completed": doc["outcome"] == "COMPLETED",
            "reason": doc.get("reason", ""),
            "victims_total": doc["victims_total"], "victims_confirmed": doc["victims_confirmed"],
            "false_confirmations": doc.get("false_confirmations"),
            "first_victim_time_s": doc["first_victim_time_s"],
            "mission_time_s": doc["mission_time_s"], "path_length_m": doc["path_length_m"],
            "budget_s": doc["budget_s"], "sim_time_s": doc.get("sim_time_s"),
            "wall_time_s": doc.get("wall_time_s"), "runner": doc.get("runner"),
            "version": doc.get("version"),
        })
        for c in COUNTERS:
            row[c] = doc.get(c)
        sp = doc.get("start_pose") or {}
        row.update({"start_x": sp.get("x"), "start_y": sp.get("y"), "start_yaw": sp.get("yaw")})
        curves = doc.get("curves")
        for t in EXPLORED_AT_S:
            row["explored_m2_at_%ds" % t] = results.curve_value_at(curves, "explored_m2", t)
        row["has_curves"] = bool(curves)
        params = doc.get("params") if isinstance(doc.get("params"), dict) else {}
        w = params.get("weights")
        row["weights"] = ";".join("%s=%g" % (k, v) for k, v in sorted(w.items()) if isinstance(v, (int, float))) \
            if isinstance(w, dict) else ""
        b = results.bundle_path(rpath, doc) if rpath else None
        row["bundle"] = b or ""
        row["result_file"] = rpath or ""
    return row


def trials_frame(rows):
    df = pd.DataFrame(rows)
    if "completed" in df:
        df["completed"] = df["completed"].astype("boolean")
    return df


def _mean(xs):
    xs = [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]
    return float(np.mean(xs)) if xs else float("nan")


def _col(df, name):
    return [None if pd.isna(v) else v for v in df[name]] if name in df else [None] * len(df)


def summarise(df, reference=REFERENCE, methods=None, resamples=stats.BOOTSTRAP_RESAMPLES, pooled_label=None):
    """One row per (scenario, method) over the trials with a result: completion k/n with its
    Wilson interval, the means with bootstrap intervals, and the paired tests of the method
    against `reference` over the same (scenario, run) pairs. With pooled_label, one more row
    per method pools every scenario (pairs are still (scenario, run))."""
    df = df.assign(pair=df["scenario"].astype(str) + "/" + df["run"].astype(str))
    done = df[df["status"] == "done"] if "status" in df else df
    if methods is None:
        methods = list(dict.fromkeys(df["method"]))
    groups = [(scen, df["scenario"] == scen) for scen in dict.fromkeys(df["scenario"])]
    if pooled_label:
        groups.append((pooled_label, pd.Series(True, index=df.index)))
    out = []
    for scen, sel in groups:
        sdf = done[sel[done.index]]
        ref = sdf[sdf["method"] == reference].set_index("pair")
        for m in methods:
            mdf = sdf[sdf["method"] == m]
            allm = df[sel & (df["method"] == m)]
            if len(allm) == 0:
                continue
            n = len(mdf)
            k = int(mdf["completed"].sum()) if n else 0
            lo, hi = stats.wilson(k, n)
            row = {"scenario": scen, "method": m, "n": n, "planned": len(allm),
                   "infra": int((allm["status"] == "infra").sum()),
                   "bad_input": int((allm["status"] == "bad_input").sum()),
                   "missing": int((~allm["status"].isin(["done", "infra", "bad_input"])).sum()),
                   "completed": k, "completion_rate": k / n if n else float("nan"),
                   "completion_lo": lo, "completion_hi": hi,
                   "victims_total": int(mdf["victims_total"].max()) if n else 0}
            for col in ("victims_confirmed", "first_victim_time_s", "mission_time_s", "path_length_m"):
                vals = _col(mdf, col)
                row[col + "_mean"] = _mean(vals)
                row[col + "_lo"], row[col + "_hi"] = stats.bootstrap_mean_ci(vals, resamples=resamples)
                row[col + "_n"] = sum(1 for v in vals if v is not None)
            for t in EXPLORED_AT_S:  # issue 14: mean explored area at fixed times (runs with curves)
                vals = _col(mdf, "explored_m2_at_%ds" % t)
                row["explored_m2_at_%ds_mean" % t] = _mean(vals)
            if m != reference and len(ref):
                pairs = mdf.set_index("pair").join(ref, how="inner", lsuffix="", rsuffix="_ref")
                p, b, c = stats.mcnemar_exact(list(pairs["completed_ref"].astype(bool)),
                                              list(pairs["completed"].astype(bool)))
                row.update({"pairs": len(pairs), "p_completion": p, "discordant_ref_only": b,
                            "discordant_other_only": c})
                for col in ("first_victim_time_s", "mission_time_s", "path_length_m"):
                    pv, npairs = stats.wilcoxon_paired(_col(pairs, col + "_ref"), _col(pairs, col))
                    row["p_" + col], row["pairs_" + col] = pv, npairs
            out.append(row)
    return pd.DataFrame(out)


def best_flags(summary):
    """{(scenario, method, metric): True} for the best value per scenario (ties all best)."""
    flags = {}
    for scen, sdf in summary.groupby("scenario", sort=False):
        for metric, (_, _, better, _) in METRICS.items():
            col = "completion_rate" if metric == "completed" else metric + "_mean"
            vals = sdf[col].astype(float)
            if vals.notna().sum() == 0:
                continue
            target = vals.max() if better == "max" else vals.min()
            for m, v in zip(sdf["method"], vals):
                flags[(scen, m, metric)] = bool(not math.isnan(v) and abs(v - target) <= 1e-9 * max(1.0, abs(target)))
    return flags


def fmt_p(p):
    if p is None or (isinstance(p, float) and math.isnan(p)):
        return "–"
    if p < 0.001:
        return "<0.001"
    return "%.3f" % p


def _fmt_num(v, digits):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else "%.*f" % (digits, v)


def cells(row):
    """The table's text cells of one summary row (shared by Markdown and LaTeX)."""
    n = row["n"]
    if n:
        comp = "%d/%d (%.0f %%) [%.0f–%.0f]" % (row["completed"], n, 100 * row["completion_rate"],
                                                100 * row["completion_lo"], 100 * row["completion_hi"])
    else:
        comp = "0/0"
    def mean_ci(col, digits):
        m = row[col + "_mean"]
        if isinstance(m, float) and math.isnan(m):
            return "–"
        return "%s [%s, %s]" % (_fmt_num(m, digits), _fmt_num(row[col + "_lo"], digits),
                                _fmt_num(row[col + "_hi"], digits))
    c = {"completed": comp,
         "victims_confirmed": mean_ci("victims_confirmed", 2) + " / %d" % row["victims_total"],
         "first_victim_time_s": mean_ci("first_victim_time_s", 0)
         + (" (n=%d)" % row["first_victim_time_s_n"] if row["first_victim_time_s_n"] != n else ""),
         "mission_time_s": mean_ci("mission_time_s", 0),
         "path_length_m": mean_ci("path_length_m", 1)}
    p = {"completed": row.get("p_completion"), "first_victim_time_s": row.get("p_first_victim_time_s"),
         "mission_time_s": row.get("p_mission_time_s"), "path_length_m": row.get("p_path_length_m")}
    return c, p


HEADER = ["Scenario", "Method", "Completion k/n (%) [95 % CI]", "Victims mean [CI] / total",
          "First victim [s]", "Mission time [s]", "Path length [m]",
          "p compl.", "p first", "p time", "p path"]


def markdown_table(summary, reference=REFERENCE):
    flags = best_flags(summary)
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "|".join(["---"] * 2 + ["---:"] * (len(HEADER) - 2)) + "|"]
    for _, row in summary.iterrows():
        c, p = cells(row)
        vals = []
        for metric in METRICS:
            v = c[metric]
            vals.append("**%s**" % v if flags.get((row["scenario"], row["method"], metric)) else v)
        ps = ["ref." if row["method"] == reference else fmt_p(p[m])
              for m in ("completed", "first_victim_time_s", "mission_time_s", "path_length_m")]
        lines.append("| " + " | ".join([str(row["scenario"]), str(row["method"])] + vals + ps) + " |")
    return "\n".join(lines) + "\n"


def _tex(s):
    for a, b in (("\\", r"\textbackslash{}"), ("%", r"\%"), ("_", r"\_"), ("&", r"\&"), ("#", r"\#"),
                 ("–", "--"), ("<", r"$<$")):
        s = s.replace(a, b)
    return s


def latex_table(summary, reference=REFERENCE):
    flags = best_flags(summary)
    cols = "ll" + "r" * (len(HEADER) - 2)
    out = [r"\begin{tabular}{%s}" % cols, r"\hline",
           " & ".join(_tex(h) for h in HEADER) + r" \\", r"\hline"]
    prev = None
    for _, row in summary.iterrows():
        if prev is not None and row["scenario"] != prev:
            out.append(r"\hline")
        prev = row["scenario"]
        c, p = cells(row)
        vals = []
        for metric in METRICS:
            v = _tex(c[metric])
            vals.append(r"\textbf{%s}" % v if flags.get((row["scenario"], row["method"], metric)) else v)
        ps = ["ref." if row["method"] == reference else _tex(fmt_p(p[m]))
              for m in ("completed", "first_victim_time_s", "mission_time_s", "path_length_m")]
        out.append(" & ".join([_tex(str(row["scenario"])), _tex(str(row["method"]))] + vals + ps) + r" \\")
    out += [r"\hline", r"\end{tabular}"]
    return "\n".join(out) + "\n"


def _rank_key(row):
    return (-float(row["completion_rate"]), -float(row["victims_confirmed_mean"]), float(row["mission_time_s_mean"]))


def ranking(summary):
    """{scenario: [(method, rank)] best first}: by completion rate, then mean victims, then mean
    mission time; rank = 1 + the number of methods strictly better (ties share a rank)."""
    out = {}
    for scen, sdf in summary.groupby("scenario", sort=False):
        sdf = sdf[sdf["n"] > 0]
        keys = {m: _rank_key(r) for m, r in zip(sdf["method"], (r for _, r in sdf.iterrows()))}
        order = sorted(keys, key=lambda m: keys[m])
        out[scen] = [(m, 1 + sum(1 for o in keys if keys[o] < keys[m])) for m in order]
    return out
