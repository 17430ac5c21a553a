"""evaluate: the batch evaluator of the four-method study (see go2_rescue/README.md, "Evaluation")."""
import argparse
import concurrent.futures as cf
import json
import os
import platform
import shlex
import signal
import sys
import time

from . import analysis, execution, results, trials as trials_mod

DEFAULT_METHODS = ["sa", "ig", "nf", "ra"]


def build_parser():
    ap = argparse.ArgumentParser(
        prog="evaluate", description="Runs and analyses the go2_rescue frontier-method study "
        "(one trial = scenario x method x run; paired start perturbations).")
    ap.add_argument("--scenarios", nargs="+", default=["s1", "s2"], metavar="S",
                    help="s1, s2 (shipped) or scenario files (default: s1 s2)")
    ap.add_argument("--methods", nargs="+", default=None, metavar="M",
                    help="methods (default: sa ig nf ra; with --ablate: sa)")
    ap.add_argument("--runs", type=int, default=20, help="runs per scenario and method (default 20)")
    ap.add_argument("--first-run", type=int, default=0, help="index of the first run (default 0)")
    ap.add_argument("--ablate", action="store_true",
                    help="add sa with each of w_info, w_observation, w_rescue, w_terrain, w_distance = 0")
    ap.add_argument("--set", dest="sets", action="append", metavar="KEY=VALUE",
                    help="parameter override for every trial (passed to the runner), repeatable")
    ap.add_argument("--budget-s", type=float, default=None, help="mission time budget (default: the scenario's)")
    ap.add_argument("--out", default="build/study", help="study folder (default build/study)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="trials at once (default nproc)")
    ap.add_argument("--runner", choices=["inprocess", "ros"], default="inprocess",
                    help="inprocess: rosrun go2_rescue mission_runner; ros: roslaunch go2_rescue mission.launch")
    ap.add_argument("--runner-exe", default=None,
                    help="executable used instead of mission_runner / roslaunch (same arguments)")
    ap.add_argument("--trial-timeout-s", type=float, default=1800.0,
                    help="wall-clock limit per trial attempt (default 1800)")
    ap.add_argument("--retries", type=int, default=1, help="retries of an infrastructure failure (default 1)")
    ap.add_argument("--backend", choices=["local", "slurm"], default="local")
    ap.add_argument("--slurm-partition", default=None, help="sbatch --partition (default: the cluster's default)")
    ap.add_argument("--list-trials", action="store_true", help="print the trial ids, one a line, and exit")
    ap.add_argument("--trial", nargs="+", metavar="ID", help="run only these trials (no analysis)")
    ap.add_argument("--reuse-any-version", action="store_true",
                    help="resume with results of any code version (default: a result that another code "
                    "version wrote is stale and its trial runs again)")
    ap.add_argument("--collect", action="store_true", help="run nothing; analyse the results in --out")
    ap.add_argument("--no-figures", action="store_true", help="skip the figures")
    ap.add_argument("--name", default=None, help="study name in the docs (default: the --out folder's name)")
    ap.add_argument("--docs", default=None, metavar="FILE",
                    help="write the results document (e.g. docs/results.md) from --out and --report-dirs")
    ap.add_argument("--report-dirs", nargs="*", default=[], metavar="DIR",
                    help="further analysed study folders to include in --docs (missing ones are skipped)")
    ap.add_argument("--docs-only", action="store_true",
                    help="only write --docs from already analysed folders (--out and --report-dirs)")
    return ap


def study_argv(ns, scenarios):
    """The arguments that define the trials (what --trial needs to find one)."""
    a = ["--scenarios"] + [s.path for s in scenarios] + ["--runs", str(ns.runs), "--first-run", str(ns.first_run),
                                                          "--out", os.path.abspath(ns.out), "--runner", ns.runner,
                                                          "--trial-timeout-s", repr(ns.trial_timeout_s),
                                                          "--retries", str(ns.retries)]
    if ns.methods:
        a += ["--methods"] + ns.methods
    if ns.ablate:
        a.append("--ablate")
    for s in ns.sets or []:
        a += ["--set", s]
    if ns.budget_s is not None:
        a += ["--budget-s", repr(ns.budget_s)]
    if ns.runner_exe:
        a += ["--runner-exe", os.path.abspath(ns.runner_exe)]
    if ns.reuse_any_version:
        a.append("--reuse-any-version")
    return a


def machine_info():
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem_gb = None
    try:
        mem_gb = round(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30, 1)
    except (ValueError, OSError):
        pass
    return {"nproc": os.cpu_count(), "cpu_model": model or platform.processor(), "memory_gb": mem_gb,
            "system": "%s %s" % (platform.system(), platform.release()), "hostname": platform.node(),
            "python": platform.python_version()}


def variants_of(ns):
    methods = ns.methods or (["sa"] if ns.ablate else DEFAULT_METHODS)
    v = trials_mod.base_variants(methods)
    if ns.ablate:
        if "sa" not in methods:
            raise ValueError("--ablate compares against sa: keep sa in --methods")
        v += trials_mod.ablation_variants()
    return v


class Progress:
    """tqdm bar with ETA and running counts: COMPLETED per method over finished trials."""

    def __init__(self, trials, done_docs):
        from tqdm import tqdm
        self.labels = list(dict.fromkeys(t.variant.label for t in trials))
        self.finished = {m: 0 for m in self.labels}
        self.completed = {m: 0 for m in self.labels}
        self.infra = self.bad = 0
        for t, doc in done_docs:
            self._count(t, doc)
        self.bar = tqdm(total=len(trials), initial=len(done_docs), unit="trial", dynamic_ncols=True,
                        file=sys.stderr, smoothing=0.1)
        self._post()

    def _count(self, trial, doc):
        m = trial.variant.label
        self.finished[m] += 1
        self.completed[m] += doc["outcome"] == "COMPLETED"

    def _post(self):
        s = " ".join("%s %d/%d" % (m, self.completed[m], self.finished[m]) for m in self.labels)
        self.bar.set_postfix_str("COMPLETED %s | infra %d bad %d" % (s, self.infra, self.bad), refresh=True)

    def update(self, trial, outcome):
        if outcome.status == "done":
            self._count(trial, outcome.result)
        elif outcome.status == "infra":
            self.infra += 1
        elif outcome.status == "bad_input":
            self.bad += 1
        if outcome.status != "interrupted":
            self.bar.update(1)
        self._post()
        if outcome.status in ("infra", "bad_input"):
            self.bar.write("%s: %s: %s" % (trial.trial_id, outcome.status, outcome.reason))

    def close(self):
        self.bar.close()


class _Interrupted(Exception):
    pass


def _raise_interrupt(signum, frame):
    raise _Interrupted(signal.Signals(signum).name)


def split_done(trials, out, version):
    """(done [(trial, doc)], todo [trial]) and a count of stale results by code version:
    a valid result of another version than `version` (None: any) is not reused."""
    done, todo, stale = [], [], {}
    for t in trials:
        doc, _ = execution.existing_result(out, t)  # read once; the version is checked here
        if doc is not None and not execution.is_stale(doc, version):
            done.append((t, doc))
            continue
        todo.append(t)
        if doc is not None:
            old = results.code_version(doc)
            stale[old] = stale.get(old, 0) + 1
    if stale:
        print("evaluate: %d result(s) written by other code versions (%s) are stale and run again; this runner "
              "is %s (--reuse-any-version keeps them)"
              % (sum(stale.values()), ", ".join("%s: %d" % kv for kv in sorted(stale.items())), version),
              file=sys.stderr)
    if version is not None and version.endswith("-dirty") and done:
        print("evaluate: warning: the code version is %s (uncommitted changes): the %d reused results may come "
              "from other uncommitted changes; commit before a study" % (version, len(done)), file=sys.stderr)
    return done, todo


def run_local(trials, executor, out, jobs, version=None):
    """Runs the trials without a complete valid result of this code version; Ctrl-C/SIGTERM
    kill the running ones (their results stay absent) and leave a state the same command
    resumes."""
    done, todo = split_done(trials, out, version)
    print("evaluate: %d trials, %d with a valid result (skipped), %d to run with %d jobs"
          % (len(trials), len(done), len(todo), jobs), file=sys.stderr)
    outcomes = {}
    if not todo:
        return outcomes, False
    progress = Progress(trials, done)
    old = {s: signal.signal(s, _raise_interrupt) for s in (signal.SIGINT, signal.SIGTERM)}
    pool = cf.ThreadPoolExecutor(max_workers=jobs)
    interrupted = False
    try:
        futs = {pool.submit(executor.run, t, out): t for t in todo}
        pending = set(futs)
        while pending:
            finished, pending = cf.wait(pending, timeout=0.5, return_when=cf.FIRST_COMPLETED)
            for f in finished:
                o = f.result()
                outcomes[futs[f].trial_id] = o
                progress.update(futs[f], o)
    except (_Interrupted, KeyboardInterrupt) as e:
        interrupted = True
        progress.bar.write("evaluate: %s: stopping the running trials" % (e or "interrupted"))
        executor.kill_all()
        pool.shutdown(wait=True, cancel_futures=True)
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        pool.shutdown(wait=True, cancel_futures=True)
        progress.close()
    return outcomes, interrupted


def collect(trials, out):
    """(rows, docs): one CSV row per trial; docs[(scenario, label, run)] = result."""
    rows, docs = [], {}
    for t in trials:
        rp = execution.result_path(out, t)
        doc, why = execution.existing_result(out, t)
        attempts = execution.read_attempts(out, t)
        if doc is not None:
            status = "done"
            docs[(t.scenario.name, t.variant.label, t.run)] = doc
        elif attempts:
            last = attempts[-1]
            status = last.kind if last.kind in ("infra", "bad_input", "interrupted") else "invalid"
        else:
            status = "not_run" if why == "no result file" else "invalid"
        rows.append(analysis.trial_row(t, status, doc, rp if doc else None, attempts))
    return rows, docs


def analyse(trials, out, ns, scenarios, variants, figures=True):
    """Writes trials.csv, summary.csv, table.md, table.tex, figures/ and updates study.json."""
    from . import figures as figs
    rows, docs = collect(trials, out)
    df = analysis.trials_frame(rows)
    labels = [v.label for v in variants]
    # many scenarios (the generated worlds): also one row per method over all of them
    pooled = "all %d scenarios" % len(scenarios) if len(scenarios) > 2 else None
    summary = analysis.summarise(df, methods=labels, pooled_label=pooled)
    df.to_csv(os.path.join(out, "trials.csv"), index=False)
    summary.to_csv(os.path.join(out, "summary.csv"), index=False)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(analysis.markdown_table(summary))
    with open(os.path.join(out, "table.tex"), "w") as f:
        f.write(analysis.latex_table(summary))
    fig_list = []
    if figures and len(summary) and (df["status"] == "done").any():
        fdir = os.path.join(out, "figures")
        fig_list.append(("completion_victims", figs.completion_victims(summary, labels, fdir)))
        fig_list.append(("distributions", figs.distributions(df, labels, fdir)))
        # the overlay shows the four base methods (ablation variants would crowd it)
        base = [v.label for v in variants if not v.overrides]
        for s, k, p in figs.trajectories(df, docs, {s.name: s.path for s in scenarios}, base, fdir):
            fig_list.append(("trajectories_%s" % s, p))
        for s, p in figs.curves(df, docs, labels, fdir):
            fig_list.append(("curves_%s" % s, p))
    return df, summary, fig_list


def load_study_json(out):
    try:
        with open(os.path.join(out, "study.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def save_study_json(out, meta):
    tmp = os.path.join(out, "study.json.tmp")
    with open(tmp, "w") as f:
        json.dump(meta, f, indent=1)
    os.replace(tmp, os.path.join(out, "study.json"))


def main(argv=None):
    ns = build_parser().parse_args(argv)
    try:
        return _main(ns)
    except ValueError as e:
        print("evaluate: %s" % e, file=sys.stderr)
        return 2


def _main(ns):
    from . import report
    if ns.docs_only:
        if not ns.docs:
            raise ValueError("--docs-only needs --docs FILE")
        report.write_docs(ns.docs, [ns.out] + list(ns.report_dirs))
        print("evaluate: wrote %s" % ns.docs)
        return 0
    if ns.runs < 1 or ns.first_run < 0:
        raise ValueError("--runs must be >= 1 and --first-run >= 0")
    if ns.jobs < 1:
        raise ValueError("--jobs must be >= 1 (got %d)" % ns.jobs)
    scenarios = [trials_mod.resolve_scenario(a) for a in ns.scenarios]
    variants = variants_of(ns)
    sets = trials_mod.parse_sets(ns.sets)
    trials = trials_mod.build_trials(scenarios, variants, ns.runs, sets, ns.first_run)
    if ns.list_trials:
        for t in trials:
            print(t.trial_id)
        return 0
    out = os.path.abspath(ns.out)
    os.makedirs(out, exist_ok=True)
    needs_runner = not ns.collect  # fail before any trial (or Slurm submission) when it is missing
    runner_exe = execution.resolve_runner(ns.runner, ns.runner_exe) if needs_runner else ns.runner_exe
    executor = execution.TrialExecutor(runner=ns.runner, runner_exe=runner_exe, timeout_s=ns.trial_timeout_s,
                                       retries=ns.retries, budget_s=ns.budget_s)
    version = None
    if needs_runner and not ns.reuse_any_version:
        version = execution.runner_version(ns.runner, runner_exe)
        if version is None:
            print("evaluate: warning: cannot tell the runner's code version (%s --version): results of any "
                  "version are reused" % (runner_exe or "roslaunch"), file=sys.stderr)
    if ns.trial:
        index = trials_mod.trial_index(trials)
        unknown = [i for i in ns.trial if i not in index]
        if unknown:
            raise ValueError("unknown trial id %s (see --list-trials with the same options)" % ", ".join(unknown))
        # Ctrl-C / SIGTERM (scancel, GNU parallel's kill) stop the runner's whole process group
        old = {s: signal.signal(s, lambda signum, frame: executor.stop.set()) for s in (signal.SIGINT, signal.SIGTERM)}
        worst = 0
        try:
            for tid in ns.trial:
                t = index[tid]
                doc, _ = execution.existing_result(out, t, version)
                if doc is not None:
                    print("%s: skipped (valid result exists): %s" % (tid, doc["outcome"]))
                    continue
                o = executor.run(t, out)
                print("%s: %s%s" % (tid, o.status, ": " + (o.result["outcome"] if o.result else o.reason)), flush=True)
                worst = max(worst, {"done": 0, "infra": 1, "bad_input": 2, "interrupted": 130}[o.status])
                if o.status == "interrupted":
                    break
        finally:
            for s, h in old.items():
                signal.signal(s, h)
        return worst
    meta = load_study_json(out)
    meta.update({"name": ns.name or meta.get("name") or os.path.basename(out),
                 "study_argv": study_argv(ns, scenarios),
                 "scenarios": [{"name": s.name, "path": s.path, "arg": s.arg} for s in scenarios],
                 "methods": [{"label": v.label, "method": v.method, "overrides": list(map(list, v.overrides))}
                             for v in variants],
                 "runs": ns.runs, "first_run": ns.first_run, "budget_s": ns.budget_s, "sets": ns.sets or [],
                 "runner": ns.runner, "trials": len(trials)})
    meta.setdefault("sessions", [])
    interrupted = False
    if not ns.collect:
        t0, started = time.monotonic(), time.strftime("%Y-%m-%dT%H:%M:%S%z")
        if ns.backend == "slurm":
            from . import slurm
            todo = split_done(trials, out, version)[1]
            try:
                slurm.run_array(todo, out, study_argv(ns, scenarios), jobs=ns.jobs, partition=ns.slurm_partition)
            except KeyboardInterrupt:
                interrupted = True  # the array was cancelled; finished trials stay
            n_run = len(todo)
        else:
            outcomes, interrupted = run_local(trials, executor, out, ns.jobs, version)
            n_run = len(outcomes)
        if n_run:
            meta["sessions"].append({"started": started, "elapsed_s": round(time.monotonic() - t0, 1),
                                     "trials_run": n_run, "jobs": ns.jobs, "backend": ns.backend,
                                     "interrupted": interrupted, "version": version,
                                     "command": " ".join(map(shlex.quote, sys.argv)),
                                     "machine": machine_info()})
        save_study_json(out, meta)
        if interrupted:
            print("evaluate: interrupted; finished trials are kept, rerun the same command to resume",
                  file=sys.stderr)
            return 130
    save_study_json(out, meta)
    df, summary, figs = analyse(trials, out, ns, scenarios, variants, figures=not ns.no_figures)
    meta["analysed"] = time.strftime("%Y-%m-%dT%H:%M:%S%z")
    meta["pooled_label"] = "all %d scenarios" % len(scenarios) if len(scenarios) > 2 else None
    meta["figures"] = {name: [os.path.relpath(p, out) for p in paths] for name, paths in figs}
    save_study_json(out, meta)
    counts = df["status"].value_counts().to_dict()
    print("evaluate: %s -> %s (trials.csv, summary.csv, table.md, table.tex%s)"
          % (", ".join("%s %d" % kv for kv in sorted(counts.items())), out, ", figures/" if figs else ""))
    print(analysis.markdown_table(summary))
    if ns.docs:
        report.write_docs(ns.docs, [out] + list(ns.report_dirs))
        print("evaluate: wrote %s" % ns.docs)
    return 0 if counts.get("done", 0) == len(df) else 1
