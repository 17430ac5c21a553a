"""scripts/trace_report on a constructed result and trace: standstill causes as the supervisor
counts standstill, flip-flops as it counts them, a clear error for a bad file."""
import importlib.machinery
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "trace_report")
loader = importlib.machinery.SourceFileLoader("trace_report", SCRIPT)
spec = importlib.util.spec_from_loader("trace_report", loader)
TR = importlib.util.module_from_spec(spec)
loader.exec_module(TR)


def drive(t, mode="tracking", **factors):
    f = {"curvature": 1.0, "proximity": 1.0, "terrain": 1.0, "approach": 1.0, "collision": 1.0}
    f.update(factors)
    return {"t": t, "drive": mode, "factors": f}


def planner(t, goal, switch=""):
    return {"t": t, "planner": "exploring", "switch": switch, "goal": goal}


class Standstill(unittest.TestCase):
    def test_samples_are_counted_and_attributed_as_the_supervisor_counts_them(self):
        # 0-1 s walking, 1-3 s creeping (proximity), 3-4 s turning in place, 4-5 s RECOVERING
        # (a goal in force: counted), 5-6 s creeping while tracking at full factors, 6-7 s
        # ABORTED (no goal in force: not counted).
        traj = [[0, 0.0, 0, 0], [1, 0.5, 0, 0], [2, 0.55, 0, 0], [3, 0.6, 0, 0], [4, 0.6, 0, 1.0],
                [5, 0.6, 0, 1.0], [6, 0.65, 0, 1.0], [7, 0.65, 0, 1.0]]
        lines = [{"t": 0.0, "controller": "ACTIVE"}, drive(1.0), drive(2.0, proximity=0.1),
                 drive(3.0, proximity=0.2), drive(4.0, "rotating"),
                 {"t": 4.5, "controller": "RECOVERING"}, drive(5.0, "back_off"),
                 {"t": 5.0, "controller": "ACTIVE"}, drive(6.0),
                 {"t": 6.5, "controller": "ABORTED"}, drive(7.0)]
        still = TR.standstill({"trajectory": traj}, lines)
        self.assertEqual([s[0] for s in still], [2, 3, 4, 5, 6])
        self.assertEqual([s[1] for s in still],
                         ["tracking, proximity", "tracking, proximity", "rotating", "back_off",
                          "tracking, base slower than the command"])


class FlipFlops(unittest.TestCase):
    def test_an_unreported_move_back_within_the_window_is_one(self):
        A, B, C = [1.0, 1.0], [1.7, 1.0], [5.0, 5.0]
        lines = [planner(1, A, "first_goal"), planner(2, A), planner(3, B), planner(4, A)]
        flips = TR.flip_flops(lines)
        self.assertEqual(len(flips), 1)
        self.assertEqual(flips[0][0], 4)
        self.assertEqual(flips[0][3], "")
        # A goal drifting 0.3 m per cycle is the same goal: no switch, no flip-flop.
        drift = [planner(t, [1.0 + 0.3 * t, 1.0]) for t in range(6)]
        self.assertEqual(TR.flip_flops(drift), [])
        # Back after more than 5 decisions: not a flip-flop.
        late = [planner(1, A, "first_goal"), planner(2, B, "better_score")]
        late += [planner(t, C) for t in range(3, 9)] + [planner(9, A, "better_score")]
        self.assertEqual(TR.flip_flops(late), [])


class Cli(unittest.TestCase):
    def test_report_and_bad_files(self):
        with tempfile.TemporaryDirectory() as d:
            res, tr = os.path.join(d, "r.json"), os.path.join(d, "t.jsonl")
            with open(res, "w") as f:
                json.dump({"trajectory": [[0, 0, 0, 0], [1, 0, 0, 0]], "standstill_s": 1.0,
                           "flip_flops": 0}, f)
            with open(tr, "w") as f:
                f.write(json.dumps({"t": 0.0, "controller": "ACTIVE"}) + "\n")
                f.write(json.dumps(drive(1.0, collision=0.0)) + "\n")
            out = subprocess.run(["/usr/bin/python3", SCRIPT, res, tr], capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("standstill 1 s", out.stdout)
            self.assertIn("tracking, collision", out.stdout)
            with open(tr, "a") as f:
                f.write("{not json\n")
            bad = subprocess.run(["/usr/bin/python3", SCRIPT, res, tr], capture_output=True, text=True)
            self.assertEqual(bad.returncode, 2)
            self.assertIn("line 3", bad.stderr)
            missing = subprocess.run(["/usr/bin/python3", SCRIPT, os.path.join(d, "none.json"), tr],
                                     capture_output=True, text=True)
            self.assertEqual(missing.returncode, 2)
            self.assertIn("none.json", missing.stderr)


if __name__ == "__main__":
    unittest.main()
