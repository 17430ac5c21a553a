"""Shared helpers of the evaluator's tests (not a test module itself)."""
import copy
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.dirname(HERE)
try:
    import go2_rescue_eval  # noqa: F401  (devel space, catkin_python_setup)
except ImportError:
    sys.path.insert(0, os.path.join(PKG, "src"))

FAKE_RUNNER = os.path.join(HERE, "fake_mission_runner")
EVALUATE = os.path.join(PKG, "scripts", "evaluate")
PYTHON = "/usr/bin/python3"

VALID = {
    "schema": "go2_rescue/mission_result/1", "complete": True, "scenario": "s1", "scenario_file": "/x/s1.yaml",
    "scenario_sha1": "0" * 40, "method": "sa", "scorer": "go2_frontier/SituationAwareScorer", "seed": 11,
    "spawn_seed": 22, "start_pose": {"x": 1.0, "y": 6.0, "yaw": 0.0}, "runner": "inprocess",
    "outcome": "COMPLETED", "reason": "all 1 victims confirmed", "budget_s": 1000.0, "victims_total": 1,
    "victims_confirmed": 1, "false_confirmations": 0, "first_victim_time_s": 120.5, "mission_time_s": 120.5,
    "path_length_m": 40.2, "falls": 0, "collisions": 0, "recoveries": 0, "aborted_goals": 0,
    "frontier_decisions": 12, "goal_switches": 1, "trajectory": [[0.0, 1.0, 6.0, 0.0], [1.0, 1.3, 6.0, 0.0]],
    "confirmations": [], "sim_time_s": 120.5, "wall_time_s": 30.0, "study_valid": True, "version": "abc",
    "params": {},
}


def valid_result(**changes):
    d = copy.deepcopy(VALID)
    d.update(changes)
    return d
