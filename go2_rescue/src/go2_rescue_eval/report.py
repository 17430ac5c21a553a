"""docs/results.md from analysed study folders (study.json, summary.csv, trials.csv, table.md,
figures/). Every number in the document is computed here from those files."""
import json
import math
import os
import shutil
import subprocess
import time

import pandas as pd

from . import analysis, stats, trials as trials_mod

REF = analysis.REFERENCE


def _load(study_dir):
    with open(os.path.join(study_dir, "study.json")) as f:
        meta = json.load(f)
    summary = pd.read_csv(os.path.join(study_dir, "summary.csv"))
    df = pd.read_csv(os.path.join(study_dir, "trials.csv"))
    with open(os.path.join(study_dir, "table.md")) as f:
        table = f.read()
    return meta, summary, df, table


def _pct(k, n):
    return "%d/%d (%.0f %%)" % (k, n, 100.0 * k / n) if n else "0/0"


def _hms(s):
    s = int(round(s))
    return "%d h %02d min %02d s" % (s // 3600, s % 3600 // 60, s % 60) if s >= 3600 else "%d min %02d s" % (s // 60, s % 60)


def _isnum(v):
    return v is not None and not (isinstance(v, float) and math.isnan(v))


def _result_versions(done):
    """The code versions recorded in the done trials' result files, sorted."""
    return sorted(set(str(v) for v in done.get("version", pd.Series(dtype=str)).dropna()))


def accounting(meta, df):
    """Lines: planned trials, results, infrastructure failures apart from mission outcomes."""
    st = df["status"].value_counts().to_dict()
    done = df[df["status"] == "done"]
    retried = int(df["infra_failures"].fillna(0).astype(int).sum())
    lines = ["- Trials: %d planned, %d with a result, %d infrastructure failures after %s, %d bad input, %d not run."
             % (len(df), st.get("done", 0), st.get("infra", 0), "one retry", st.get("bad_input", 0),
                len(df) - st.get("done", 0) - st.get("infra", 0) - st.get("bad_input", 0)),
             "- Infrastructure failures seen (hangs killed at the wall-clock limit, crashes, missing or "
             "corrupt results), including those a retry recovered: %d; they are not mission outcomes and "
             "are excluded from every statistic." % retried]
    if len(done):
        oc = done["outcome"].value_counts().to_dict()
        lines.append("- Mission outcomes: " + ", ".join("%s %d" % kv for kv in sorted(oc.items())) + ".")
        vers = _result_versions(done)
        if vers:
            lines.append("- Code version(s) in the result files: " + ", ".join("`%s`" % v for v in vers) + ".")
    for _, r in df[df["status"].isin(["infra", "bad_input"])].iterrows():
        lines.append("  - `%s`: %s: %s" % (r["trial_id"], r["status"], r.get("status_reason", "")))
    return lines


def timing(meta, df):
    ses = meta.get("sessions", [])
    lines = []
    done = df[df["status"] == "done"]
    vers = set(_result_versions(done))
    # Sessions record the code version they ran; those of another version than the results'
    # ran trials that were rerun since (stale results) and do not count here.
    other = [s for s in ses if s.get("version") is not None and s["version"] not in vers]
    ses = [s for s in ses if s not in other]
    if ses:
        total = sum(s["elapsed_s"] for s in ses)
        n = sum(s["trials_run"] for s in ses)
        m = ses[-1].get("machine", {})
        kinds = list(dict.fromkeys("%d jobs, %s backend" % (s["jobs"], s["backend"]) for s in ses))
        lines.append("- Wall time: %s for %d trial runs in %d evaluator session(s) (%s); %.1f trials per hour."
                     % (_hms(total), n, len(ses), ", ".join(kinds), 3600.0 * n / total if total > 0 else float("nan")))
        if len(ses) > 1:
            lines.append("  (the last session: %s for %d trial runs)" % (_hms(ses[-1]["elapsed_s"]), ses[-1]["trials_run"]))
        if n > len(done) and any(s.get("version") is None for s in ses):
            lines.append("  (%d trial runs for %d results: the sessions include runs whose results were replaced "
                         "later, by reruns of failed trials or of results another code version wrote; a session "
                         "without a recorded code version cannot be told apart)" % (n, len(done)))
        if other:
            lines.append("  (not counted: %d session(s) of other code versions, %s, whose results were rerun)"
                         % (len(other), ", ".join(sorted(set("`%s`" % s["version"] for s in other)))))
        lines.append("- Machine: %s CPUs (`nproc`), %s, %s GB RAM, %s."
                     % (m.get("nproc"), m.get("cpu_model"), m.get("memory_gb"), m.get("system")))
    if len(done) and "wall_time_s" in done and done["wall_time_s"].notna().any():
        w = done["wall_time_s"].dropna().astype(float)
        st = done["sim_time_s"].dropna().astype(float) if "sim_time_s" in done else pd.Series(dtype=float)
        lines.append("- Per trial (runner's own wall time): mean %.1f s, max %.1f s%s."
                     % (w.mean(), w.max(), "; simulated %.0f s of sim time in %.0f s of wall time (%.1fx real time)"
                        % (st.sum(), w.sum(), st.sum() / w.sum()) if len(st) and w.sum() > 0 else ""))
    return lines


def comparison(summary, df, pooled_label=None, paper=True):
    """The ranking statement and the paired-test statement, generated from the data (a pooled
    row is ranked too but not counted as a scenario)."""
    lines = []
    ranks = analysis.ranking(summary)
    first = []
    for scen, ranked in ranks.items():
        sdf = summary[summary["scenario"] == scen].set_index("method")
        order = [m for m, _ in ranked]
        desc = ", ".join("%d. %s %s" % (rk, m, _pct(int(sdf.loc[m, "completed"]), int(sdf.loc[m, "n"])))
                         for m, rk in ranked)
        lines.append("- **%s**, ranked by completion, then mean victims, then mean mission time (ties share "
                     "a rank): %s." % (scen, desc))
        if REF in order:
            if scen != pooled_label:
                first.append((scen, dict(ranked)[REF], len(order)))
            tests = []
            for m in order:
                if m == REF:
                    continue
                r, ref = sdf.loc[m], sdf.loc[REF]
                sig = []
                if _isnum(r.get("p_completion")) and r["p_completion"] < 0.05:
                    more = r["discordant_ref_only"] > r["discordant_other_only"]
                    sig.append("completion (p %s, sa %s)" % (analysis.fmt_p(r["p_completion"]),
                                                              "higher" if more else "lower"))
                for name, col in (("first-victim time", "first_victim_time_s"), ("mission time", "mission_time_s"),
                                  ("path length", "path_length_m")):
                    p = r.get("p_" + col)
                    if _isnum(p) and p < 0.05:
                        lower = ref[col + "_mean"] < r[col + "_mean"]
                        sig.append("%s (p %s, sa %s on average)" % (name, analysis.fmt_p(p),
                                                                   "lower" if lower else "higher"))
                tests.append("%s vs sa: %s" % (m, "differs at the 5 %% level in %s" % ", ".join(sig) if sig
                                               else "no paired test below 5 %"))
            if tests:
                lines.append("  Paired tests: " + "; ".join(tests) + ".")
    if first and paper:
        top = [s for s, p, _ in first if p == 1]
        lines.append("")
        lines.append("The paper proposes sa (situation-aware prioritisation) and compares it with the same three "
                     "baselines. In our data sa ranks first in %d of %d scenario(s)%s%s. The paper's Table I is "
                     "not in this repository, so which of these rankings agree with it must be read against the "
                     "paper itself; the ranks and p-values above are the facts to compare."
                     % (len(top), len(first), " (%s)" % ", ".join(top) if top else "",
                        "; elsewhere: " + ", ".join("%s rank %d of %d" % (s, p, n) for s, p, n in first if p != 1)
                        if len(top) < len(first) else ""))
    done = df[df["status"] == "done"]
    if len(done):
        speeds = []
        for scen, sdf in done.groupby("scenario", sort=False):
            t = sdf["mission_time_s"].astype(float)
            L = sdf["path_length_m"].astype(float)
            speeds.append("%s %.2f m/s (mean path %.1f m, mean mission time %.0f s)"
                          % (scen, L.sum() / t.sum() if t.sum() > 0 else float("nan"), L.mean(), t.mean()))
        lines.append("")
        lines.append("Absolute times depend on the robot and simulator more than on the method: averaged over all "
                     "methods and runs, our simulated Go2 covered %s.%s" % ("; ".join(speeds), (
                         " A faster or slower robot than the paper's shifts every method's times together, so "
                         "rankings and paired differences carry over better than seconds.") if paper else ""))
    return lines


def weights_section():
    pkg = trials_mod.package_dir()
    path = os.path.join(pkg, "config", "methods.yaml")
    lines = ["## Weights", ""]
    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        return lines + ["`config/methods.yaml` unreadable: %s" % e, ""]
    origin = ""
    try:
        origin = subprocess.run(["git", "log", "-1", "--format=%h %ad %s", "--date=short", "--", "config/methods.yaml"],
                                cwd=pkg, capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    lines.append("Every trial used the weights of `go2_rescue/config/methods.yaml` (the one place for them; the "
                 "ablation overrides one sa weight at a time, as labelled). The file as read when this document "
                 "was generated%s:" % (", last changed in commit %s" % origin if origin else ""))
    return lines + ["", "```yaml", text.rstrip(), "```", ""]


def study_section(study_dir, docs_dir):
    meta, summary, df, table = _load(study_dir)
    name = meta.get("name") or os.path.basename(study_dir)
    lines = ["## %s" % name, ""]
    ses = meta.get("sessions", [])
    if ses:
        lines += ["Command (last session): `%s`" % ses[-1]["command"], ""]
    scen = ", ".join("%s (`%s`)" % (s["name"], os.path.basename(s["path"])) for s in meta.get("scenarios", []))
    lines += ["- Scenarios: %s; methods: %s; runs %d (from run %d); budget: %s; runner: %s."
              % (scen, ", ".join(m["label"] for m in meta.get("methods", [])), meta.get("runs", 0),
                 meta.get("first_run", 0), "%g s" % meta["budget_s"] if meta.get("budget_s") else "the scenario's",
                 meta.get("runner"))]
    abl = [m for m in meta.get("methods", []) if m["overrides"]]
    if abl:
        lines.append("- Ablation: " + "; ".join("%s = sa with %s" % (m["label"], ", ".join("%s=%s" % tuple(o) for o in m["overrides"]))
                                                for m in abl) + ".")
    lines += accounting(meta, df) + timing(meta, df)
    if "weights" in df:
        used = df[df["status"] == "done"].groupby("method", sort=False)["weights"].agg(
            lambda w: sorted(set(str(x) for x in w.dropna() if str(x))))
        shown = ["%s: %s" % (m, " | ".join("`%s`" % x for x in ws)) for m, ws in used.items() if ws]
        if shown:
            lines.append("- Weights in the result files (`params.weights`): " + "; ".join(shown) + ".")
    lines.append("")
    lines += ["### Table", "", table,
              "Completion as k/n (%%) with the Wilson 95 %% interval; means with seeded percentile-bootstrap 95 %% "
              "intervals (%d resamples); first-victim time over runs with at least one victim (n shown when "
              "smaller); bold: best per scenario. p: paired tests against sa over the same (scenario, run) pairs: "
              "exact McNemar on completion, Wilcoxon signed-rank on first-victim time, mission time and path length "
              "(pairs where both are defined). LaTeX: `table.tex`; every trial: `trials.csv` in the study folder."
              % stats.BOOTSTRAP_RESAMPLES, ""]
    figs = meta.get("figures", {})
    if figs:
        # The study folder's name (no spaces: Markdown image paths must not break).
        dest = os.path.join(docs_dir, "results", os.path.basename(os.path.normpath(study_dir)))
        if os.path.isdir(dest):
            shutil.rmtree(dest)
        os.makedirs(dest)
        lines += ["### Figures", ""]
        for fname, paths in figs.items():
            png = [p for p in paths if p.endswith(".png")]
            if not png:
                continue
            shutil.copy(os.path.join(study_dir, png[0]), os.path.join(dest, os.path.basename(png[0])))
            rel = os.path.relpath(os.path.join(dest, os.path.basename(png[0])), docs_dir)
            lines += ["![%s](%s)" % (fname, rel), ""]
        lines += ["(PDF versions in the study folder's `figures/`. Trajectory overlays: the lowest run with a "
                  "result for every method, all from the same start; walls, boxes, rubble (hatched) from the "
                  "scenario file; victims as red stars.)", ""]
    if REF in set(summary["method"]) and len(set(summary["method"])) > 1:
        # the paper's scenarios are S1 and S2: only a study of those is compared with it
        paper = {"s1", "s2"} <= {s["name"] for s in meta.get("scenarios", [])}
        lines += ["### Ranking%s" % (" and comparison with the paper" if paper else ""), ""]
        lines += comparison(summary, df, meta.get("pooled_label"), paper) + [""]
    return lines


def write_docs(path, study_dirs):
    docs_dir = os.path.dirname(os.path.abspath(path))
    present = [d for d in study_dirs if os.path.isfile(os.path.join(d, "study.json"))
               and os.path.isfile(os.path.join(d, "summary.csv"))]
    if not present:
        raise ValueError("--docs: no analysed study folder among %s" % ", ".join(study_dirs))
    lines = ["# Results of the frontier-method study", "",
             "Generated by `rosrun go2_rescue evaluate --docs` on %s from the result files of the study folders "
             "below; no number in this file is typed by hand. `make evaluate` reruns the paper's study "
             "(S1, S2 x sa, ig, nf, ra x 20 runs), `make evaluate-extra` the generalisation set and the "
             "ablation; both regenerate this file." % time.strftime("%Y-%m-%d %H:%M %Z"), ""]
    for d in present:
        lines += study_section(os.path.abspath(d), docs_dir)
    lines += weights_section()
    os.makedirs(docs_dir, exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines).rstrip() + "\n")
    os.replace(tmp, path)
