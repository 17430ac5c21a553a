"""Trials of a study: (scenario, method variant, run k), with seeds derived from (scenario, k).

The start perturbation (spawn_seed) and the sensor-noise seed depend on the scenario's
name and the run index only, never on the method: all methods of run k start from the
same pose with the same noise stream (a paired design).
"""
import hashlib
import os
import re
import subprocess
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import yaml

SHIPPED_SCENARIOS = ("s1", "s2")
# sa's five weights; --ablate sets each to zero in turn.
ABLATION_WEIGHTS = ("w_info", "w_observation", "w_rescue", "w_terrain", "w_distance")
SA_CLASS = "SituationAwareScorer"
# mission_runner's --set keys start with the config section; the scorer weights are in 'planner'
ABLATION_PREFIX = "planner/"
_ID_SAFE = re.compile(r"[^A-Za-z0-9_-]+")


SEED_RANGE = 1000000  # seeds in [0, 1e6): inside mission_runner's accepted [0, 2e6]


def derive_seed(scenario_name: str, run: int, purpose: str) -> int:
    """Stable seed in [0, SEED_RANGE) from (scenario name, run index, purpose); purpose is
    'spawn' or 'noise'. SHA-256 of a fixed text, so it is the same on every machine and
    Python version (unlike hash()), and distinct purposes give independent streams.
    """
    if run < 0:
        raise ValueError("run index must be >= 0 (got %d)" % run)
    text = "go2_rescue/%s/%s/%d" % (purpose, scenario_name, run)
    return int.from_bytes(hashlib.sha256(text.encode("utf-8")).digest()[:8], "big") % SEED_RANGE


def spawn_seed(scenario_name: str, run: int) -> int:
    return derive_seed(scenario_name, run, "spawn")


def noise_seed(scenario_name: str, run: int) -> int:
    return derive_seed(scenario_name, run, "noise")


@dataclass(frozen=True)
class Scenario:
    name: str  # the file's `name` field (seeds are derived from it)
    path: str  # absolute path of the YAML file
    arg: str  # what the user typed (s1, s2 or a file)


def package_dir() -> str:
    """go2_rescue's source folder: rospack when available, else relative to this module."""
    here = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    if os.path.isfile(os.path.join(here, "package.xml")):
        return here
    try:
        out = subprocess.run(["rospack", "find", "go2_rescue"], capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError) as e:
        raise RuntimeError("cannot locate the go2_rescue package (rospack find go2_rescue failed: %s)" % e)


def resolve_scenario(arg: str) -> Scenario:
    """'s1'/'s2' -> the shipped file; anything else is a path. Raises ValueError with the reason."""
    if arg in SHIPPED_SCENARIOS:
        path = os.path.join(package_dir(), "scenarios", arg + ".yaml")
    else:
        path = os.path.abspath(arg)
    if not os.path.isfile(path):
        raise ValueError("scenario %s: no such file (%s)" % (arg, path))
    try:
        with open(path) as f:
            doc = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ValueError("scenario %s: not YAML: %s" % (arg, str(e).splitlines()[0]))
    if not isinstance(doc, dict) or not isinstance(doc.get("name"), str) or not doc["name"]:
        raise ValueError("scenario %s: missing string field 'name'" % arg)
    return Scenario(name=doc["name"], path=path, arg=arg)


@dataclass(frozen=True)
class Variant:
    """A method as run in the study: the scorer plus parameter overrides (the ablation)."""
    label: str  # column/row name: 'sa', 'ig', 'sa-w_rescue0', ...
    method: str  # what the runner gets as --method
    overrides: Tuple[Tuple[str, str], ...] = ()


def base_variants(methods: List[str]) -> List[Variant]:
    return [Variant(label=m, method=m) for m in methods]


def ablation_variants() -> List[Variant]:
    return [Variant(label="sa-%s0" % w, method="sa", overrides=(("%s%s/%s" % (ABLATION_PREFIX, SA_CLASS, w), "0"),))
            for w in ABLATION_WEIGHTS]


@dataclass(frozen=True)
class Trial:
    scenario: Scenario
    variant: Variant
    run: int
    seed: int
    spawn_seed: int
    overrides: Tuple[Tuple[str, str], ...] = field(default=())  # variant + global --set

    @property
    def trial_id(self) -> str:
        return "%s.%s.r%02d" % (_ID_SAFE.sub("_", self.scenario.name), self.variant.label, self.run)

    @property
    def method(self) -> str:
        return self.variant.method


def build_trials(scenarios: List[Scenario], variants: List[Variant], runs: int,
                 global_sets: Tuple[Tuple[str, str], ...] = (), first_run: int = 0) -> List[Trial]:
    """All trials, ordered run-major (run 0 of every scenario and method first), so a partial
    study already has complete pairs."""
    names = [s.name for s in scenarios]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError("two scenarios share the name %s (seeds and trial ids derive from it)" % ", ".join(dup))
    labels = [v.label for v in variants]
    if len(set(labels)) != len(labels):
        raise ValueError("a method is listed twice: %s" % " ".join(labels))
    trials = []
    for k in range(first_run, first_run + runs):
        for s in scenarios:
            for v in variants:
                trials.append(Trial(scenario=s, variant=v, run=k, seed=noise_seed(s.name, k),
                                    spawn_seed=spawn_seed(s.name, k),
                                    overrides=tuple(v.overrides) + tuple(global_sets)))
    return trials


def parse_sets(items: Optional[List[str]]) -> Tuple[Tuple[str, str], ...]:
    out = []
    for it in items or []:
        if "=" not in it or it.startswith("="):
            raise ValueError("--set %s: expected key=value (e.g. planner/SituationAwareScorer/w_rescue=0)" % it)
        k, v = it.split("=", 1)
        out.append((k, v))
    return tuple(out)


def trial_index(trials: List[Trial]) -> Dict[str, Trial]:
    return {t.trial_id: t for t in trials}
