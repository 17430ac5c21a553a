"""replay RESULT.json [--rviz] [--out DIR]: re-runs the trial a result file describes and checks
that the new result equals the old one (issue 14).

Same scenario file, method, seed, spawn seed, budget and overrides, in lockstep, with the
runner that wrote the file: `runner: ros` through scripts/run_mission (mission.launch,
rtf 0; --rviz: rviz open at rtf 1), `runner: inprocess` through the evaluator's trial runner
(mission_runner; --rviz switches to the ROS graph, a cross-runner comparison). Every field is
compared except the wall clock (`wall_time_s`), the code version (a different one is
reported as a warning naming both), the failure bundle's listing and, with --rviz, the
real-time factor. Exit 0 = identical, 1 = a field differs (named), 2 = unusable input
(one line naming the file or field), 3 = the replay produced no result.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys

from . import results
from . import trials as trials_mod

EXIT_IDENTICAL, EXIT_DIFFERENT, EXIT_BAD_INPUT, EXIT_NO_RESULT = 0, 1, 2, 3
ALWAYS_IGNORED = ("wall_time_s", "version", "code_version", "bundle", "host")
NEEDED = {"scenario_file": str, "method": str, "seed": int, "spawn_seed": int, "budget_s": (int, float),
          "runner": str}


class ReplayError(Exception):
    """Unusable input; the message is the one line to print."""


def load_result(path):
    """The result file as a dict; ReplayError naming the file (and field) otherwise."""
    if not os.path.exists(path):
        raise ReplayError("%s: no such file" % path)
    try:
        doc = results.load(path)
    except results.InvalidResult as e:
        raise ReplayError("%s: not a usable result file: %s" % (path, e))
    for key, types in NEEDED.items():
        if key not in doc:
            raise ReplayError("%s: field %s is missing" % (path, key))
        if not isinstance(doc[key], types) or isinstance(doc[key], bool):
            raise ReplayError("%s: field %s has the wrong type (%s)" % (path, key, type(doc[key]).__name__))
    if doc["runner"] not in ("ros", "inprocess"):
        raise ReplayError("%s: field runner is %r, not ros or inprocess" % (path, doc["runner"]))
    if not os.path.isfile(doc["scenario_file"]):
        raise ReplayError("%s: field scenario_file: %s: no such file" % (path, doc["scenario_file"]))
    overrides = doc.get("params", {}).get("overrides", []) if isinstance(doc.get("params"), dict) else []
    if not isinstance(overrides, list) or any(not isinstance(o, str) or "=" not in o for o in overrides):
        raise ReplayError("%s: field params.overrides is not a list of key=value" % path)
    return doc


def current_code_version():
    """`git describe --always --dirty` of the source tree, as the C++ codeVersion()."""
    try:
        root = os.path.join(trials_mod.package_dir(), "..")
        out = subprocess.run(["git", "-C", root, "describe", "--always", "--dirty"], capture_output=True,
                             text=True, timeout=30)
        return out.stdout.strip() if out.returncode == 0 and out.stdout.strip() else "unknown"
    except (OSError, subprocess.SubprocessError, RuntimeError):
        return "unknown"


def differences(old, new, path=""):
    """[(path, old value, new value)] of every leaf that differs (exact equality: two runs of
    the same mission give byte-identical files)."""
    out = []
    if isinstance(old, dict) and isinstance(new, dict):
        for k in list(old) + [k for k in new if k not in old]:
            p = "%s.%s" % (path, k) if path else k
            if k not in old:
                out.append((p, "<absent>", new[k]))
            elif k not in new:
                out.append((p, old[k], "<absent>"))
            else:
                out += differences(old[k], new[k], p)
    elif isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            out.append((path + ".length", len(old), len(new)))
        for i, (a, b) in enumerate(zip(old, new)):
            out += differences(a, b, "%s[%d]" % (path, i))
    elif type(old) is not type(new) and not (isinstance(old, (int, float)) and isinstance(new, (int, float))
                                                and not isinstance(old, bool) and not isinstance(new, bool)):
        out.append((path, old, new))
    elif old != new:
        out.append((path, old, new))
    return out


def _top(path):
    return path.split(".", 1)[0].split("[", 1)[0]


def compare(old, new, ignore=()):
    """(differing top-level fields in file order, {field: [(path, old, new), ...]})."""
    skip = set(ALWAYS_IGNORED) | set(ignore)

    def strip(doc):
        d = {k: v for k, v in doc.items() if k not in skip}
        for dotted in (i for i in skip if "." in i):
            head, tail = dotted.split(".", 1)
            if isinstance(d.get(head), dict) and tail in d[head]:
                d[head] = {k: v for k, v in d[head].items() if k != tail}
        return d

    by_field = {}
    for p, a, b in differences(strip(old), strip(new)):
        by_field.setdefault(_top(p), []).append((p, a, b))
    order = list(old) + [k for k in new if k not in old]
    return [k for k in order if k in by_field], by_field


def _short(v):
    text = json.dumps(v) if not isinstance(v, str) else v
    return text if len(text) <= 60 else text[:57] + "..."


def describe(fields, by_field):
    lines = []
    for f in fields:
        d = by_field[f]
        p, a, b = d[0]
        more = " (%d values differ, the first shown)" % len(d) if len(d) > 1 else ""
        lines.append("  %s: recorded %s, replay %s%s" % (p, _short(a), _short(b), more))
    return lines


def _run_ros(doc, out_dir, rviz, quiet):
    here = os.path.dirname(os.path.realpath(sys.argv[0])) if sys.argv and sys.argv[0] else ""
    run_mission = os.path.join(here, "run_mission")
    exe = [sys.executable, run_mission] if os.path.isfile(run_mission) else ["rosrun", "go2_rescue", "run_mission"]
    cmd = exe + ["--scenario", doc["scenario_file"], "--method", doc["method"], "--seed", str(doc["seed"]),
                 "--spawn-seed", str(doc["spawn_seed"]), "--budget-s", repr(float(doc["budget_s"])),
                 "--out", out_dir]
    if quiet:
        cmd.append("--quiet")
    if rviz:
        cmd += ["headless:=false", "rviz:=true", "rtf:=1"]
    subprocess.run(cmd, stdin=subprocess.DEVNULL)
    return os.path.join(out_dir, results.RESULT_NAME)


def _run_inprocess(doc, out_dir):
    from . import execution
    name = doc.get("scenario") if isinstance(doc.get("scenario"), str) else "replay"
    sets = tuple(tuple(o.split("=", 1)) for o in doc.get("params", {}).get("overrides", []))
    trial = trials_mod.Trial(scenario=trials_mod.Scenario(name=name, path=doc["scenario_file"], arg=doc["scenario_file"]),
                             variant=trials_mod.Variant(label=doc["method"], method=doc["method"]), run=0,
                             seed=doc["seed"], spawn_seed=doc["spawn_seed"], overrides=sets)
    ex = execution.TrialExecutor(runner="inprocess", retries=0, budget_s=float(doc["budget_s"]))
    try:
        ex.runner_exe = execution.resolve_runner("inprocess")
    except ValueError as e:
        raise ReplayError(str(e))
    outcome = ex.run(trial, out_dir)
    if outcome.status != "done":
        print("replay: the in-process run failed: %s (log %s)" % (
            outcome.reason, os.path.join(execution.trial_dir(out_dir, trial), "runner.log")), file=sys.stderr)
    return execution.result_path(out_dir, trial)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="replay", description=__doc__.split("\n")[0])
    ap.add_argument("result", help="a result.json (docs/result_format.md)")
    ap.add_argument("--rviz", action="store_true", help="watch it in rviz (ROS graph, rtf 1)")
    ap.add_argument("--out", default=None, help="folder of the replay (default: replay/ beside the result)")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    a = ap.parse_args(argv)
    path = os.path.abspath(a.result)
    try:
        old = load_result(path)
        out_dir = os.path.abspath(a.out or os.path.join(os.path.dirname(path), "replay"))
        if os.path.realpath(out_dir) == os.path.realpath(os.path.dirname(path)):
            raise ReplayError("--out %s: the folder of the result itself (the replay would overwrite it)" % out_dir)
    except ReplayError as e:
        print("replay: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    warned = set()

    def version_warning(recorded, now):
        if recorded != now and (recorded, now) not in warned:
            warned.add((recorded, now))
            print("replay: warning: %s was written by code version %s, this is code version %s; "
                  "a difference may come from the code" % (path, recorded, now), file=sys.stderr, flush=True)

    recorded_version = results.code_version(old)
    version_warning(recorded_version, current_code_version())
    try:
        with open(old["scenario_file"], "rb") as f:
            sha1 = hashlib.sha1(f.read()).hexdigest()
        if old.get("scenario_sha1") and sha1 != old["scenario_sha1"]:
            print("replay: warning: %s changed since the trial (sha1 %s, recorded %s)"
                  % (old["scenario_file"], sha1, old["scenario_sha1"]), file=sys.stderr)
    except OSError as e:
        print("replay: %s: field scenario_file: %s" % (path, e), file=sys.stderr)
        return EXIT_BAD_INPUT
    runner = "ros" if a.rviz else old["runner"]
    print("replay: %s / %s, seed %d, spawn seed %d, budget %g s, runner %s%s -> %s" % (
        old.get("scenario", "?"), old["method"], old["seed"], old["spawn_seed"], old["budget_s"], runner,
        " (rviz, rtf 1)" if a.rviz else "", out_dir), flush=True)
    os.makedirs(out_dir, exist_ok=True)
    try:
        new_path = _run_ros(old, out_dir, a.rviz, a.quiet) if runner == "ros" else _run_inprocess(old, out_dir)
    except ReplayError as e:
        print("replay: %s" % e, file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        new = results.load(new_path)
    except results.InvalidResult as e:
        print("replay: the replay gave no usable result (%s: %s)" % (new_path, e), file=sys.stderr)
        return EXIT_NO_RESULT
    version_warning(recorded_version, results.code_version(new))
    old_host, new_host = old.get("host"), new.get("host")
    if old_host is not None and new_host is not None and old_host != new_host:
        print("replay: warning: %s was made on %s (%s), this machine is %s (%s); lockstep missions "
              "are the same bit for bit on one CPU type, not across types (docs/mission.md, "
              "\"Determinism\"), so a difference may come from the machine"
              % (path, old_host.get("cpu"), old_host.get("simd"), new_host.get("cpu"), new_host.get("simd")),
              file=sys.stderr, flush=True)
    ignore = []
    if a.rviz:
        ignore.append("sim_mode.rtf")
    if runner != old["runner"]:
        ignore.append("runner")
        print("replay: warning: recorded with the %s runner, replayed with %s" % (old["runner"], runner),
              file=sys.stderr)
    fields, by_field = compare(old, new, ignore)
    ignored = ", ".join([f for f in ALWAYS_IGNORED if f != "code_version"] + ignore)  # its old name
    if not fields:
        print("replay: IDENTICAL: %s reproduces %s (%s %s in %.1f s of sim time; ignored: %s)" % (
            new_path, path, new.get("outcome"), new.get("reason", ""), new.get("mission_time_s", 0.0), ignored))
        return EXIT_IDENTICAL
    print("replay: DIFFERENT: %d field%s of %s differ%s in the replay %s: %s" % (
        len(fields), "" if len(fields) == 1 else "s", path, "s" if len(fields) == 1 else "", new_path,
        ", ".join(fields)))
    for line in describe(fields, by_field):
        print(line)
    return EXIT_DIFFERENT
