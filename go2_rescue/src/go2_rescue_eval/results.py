"""Reading and validating mission result files (go2_rescue/docs/result_format.md).

A file is usable iff it parses, has the schema, complete == true, the required keys with
the right types, and (for a study) belongs to the trial it sits under and is study_valid.
Optional parts are checked only when present: `curves` (issue 14) and a failure bundle
(issue 14: files next to the result; see `bundle_path`).
"""
import json
import math
import os

SCHEMA = "go2_rescue/mission_result/1"
OUTCOMES = ("COMPLETED", "TIMED_OUT", "EXPLORED", "FAILED")
CURVE_KEYS = ("t", "explored_m2", "covered_m2", "path_m", "victims")
RESULT_NAME = "result.json"
BUNDLE_NAME = "bundle"  # issue 14: a failed trial's evidence folder beside result.json

_NUM = (int, float)
# key -> (types, may be null)
REQUIRED = {
    "schema": (str, False),
    "complete": (bool, False),
    "scenario": (str, False),
    "method": (str, False),
    "seed": (int, False),
    "spawn_seed": (int, False),
    "outcome": (str, False),
    "victims_total": (int, False),
    "victims_confirmed": (int, False),
    "first_victim_time_s": (_NUM, True),
    "mission_time_s": (_NUM, False),
    "path_length_m": (_NUM, False),
    "budget_s": (_NUM, False),
}


class InvalidResult(Exception):
    """The file is missing, truncated, corrupt or does not belong to the trial."""


def _typed(value, types):
    if isinstance(value, bool) and bool not in (types if isinstance(types, tuple) else (types,)):
        return False
    return isinstance(value, types)


def validate(doc):
    """Raises InvalidResult naming the first problem of a parsed result object."""
    if not isinstance(doc, dict):
        raise InvalidResult("not a JSON object")
    if doc.get("schema") != SCHEMA:
        raise InvalidResult("schema is %r, expected %r" % (doc.get("schema"), SCHEMA))
    if doc.get("complete") is not True:
        raise InvalidResult("complete is not true")
    for key, (types, nullable) in REQUIRED.items():
        if key not in doc:
            raise InvalidResult("missing key %s" % key)
        v = doc[key]
        if v is None and nullable:
            continue
        if not _typed(v, types):
            raise InvalidResult("%s has the wrong type (%s)" % (key, type(v).__name__))
        if isinstance(v, float) and not math.isfinite(v):
            raise InvalidResult("%s is not finite" % key)
    if doc["outcome"] not in OUTCOMES:
        raise InvalidResult("outcome %r is not one of %s" % (doc["outcome"], ", ".join(OUTCOMES)))
    if not 0 <= doc["victims_confirmed"] <= doc["victims_total"]:
        raise InvalidResult("victims_confirmed %d not in [0, victims_total %d]"
                            % (doc["victims_confirmed"], doc["victims_total"]))
    if "curves" in doc:
        validate_curves(doc["curves"])


def validate_curves(curves):
    if not isinstance(curves, dict) or "t" not in curves:
        raise InvalidResult("curves is not an object with a 't' series")
    n = len(curves["t"]) if isinstance(curves["t"], list) else -1
    for key, series in curves.items():
        if not isinstance(series, list) or len(series) != n:
            raise InvalidResult("curves.%s is not a list as long as curves.t" % key)
        if any(not _typed(x, _NUM) for x in series):
            raise InvalidResult("curves.%s holds a non-number" % key)


def load(path):
    """The parsed, validated result at path; InvalidResult (with the reason) otherwise."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except FileNotFoundError:
        raise InvalidResult("no result file")
    except OSError as e:
        raise InvalidResult("unreadable: %s" % e)
    try:
        doc = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise InvalidResult("corrupt or truncated JSON (%d bytes): %s" % (len(raw), e))
    validate(doc)
    return doc


def code_version(doc):
    """The code version a result records (`code_version`, its old name `version`)."""
    return str(doc.get("code_version", doc.get("version", "unknown")))


def check_trial(doc, trial):
    """Raises InvalidResult when a valid result is not the given trial's (stale or misplaced)."""
    if doc.get("study_valid") is False:
        raise InvalidResult("study_valid is false (rigid_base, faults or odometry drift were on)")
    want = {"scenario": trial.scenario.name, "method": trial.method,
            "seed": trial.seed, "spawn_seed": trial.spawn_seed}
    for key, value in want.items():
        if doc[key] != value:
            raise InvalidResult("%s is %r, the trial has %r" % (key, doc[key], value))


def load_for_trial(path, trial):
    doc = load(path)
    check_trial(doc, trial)
    return doc


def bundle_path(result_path, doc=None):
    """The failure bundle of a result (issue 14), or None: the result's `bundle` key (an
    object {"dir": ..., "files": [...]} as the supervisor writes it, or a path; relative to
    the result's folder) or a folder named bundle/ beside it."""
    folder = os.path.dirname(os.path.abspath(result_path))
    named = doc.get("bundle") if doc is not None else None
    if isinstance(named, dict) and isinstance(named.get("dir"), str):
        named = named["dir"]
    if isinstance(named, str):
        p = os.path.join(folder, named)
        return p if os.path.exists(p) else None
    p = os.path.join(folder, BUNDLE_NAME)
    return p if os.path.isdir(p) else None


def curve_value_at(curves, key, t_s):
    """The value of a 1 Hz curve at time t_s: the last sample at or before t_s; a mission that
    ended earlier holds its last value; None when the curve is absent or starts after t_s."""
    if not curves or key not in curves or not curves["t"]:
        return None
    best = None
    for t, v in zip(curves["t"], curves[key]):
        if t <= t_s + 1e-9:
            best = v
        else:
            break
    return best
