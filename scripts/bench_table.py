#!/usr/bin/python3
"""One table of every build/bench/*.json.

Each JSON is an object of numbers (and strings); an optional "targets" object
maps a key to ">= X" or "<= X", and the table marks each target met or missed.
"""
import json
import os
import sys


def check(value, target):
    op, num = target.split()
    num = float(num)
    return value >= num if op == ">=" else value <= num


def main():
    bench_dir = sys.argv[1]
    rows = []
    for name in sorted(os.listdir(bench_dir)):
        if not name.endswith(".json"):
            continue
        with open(os.path.join(bench_dir, name)) as f:
            data = json.load(f)
        targets = data.get("targets", {})
        for key, value in data.items():
            if key == "targets" or isinstance(value, (dict, list)):
                continue
            mark = ""
            if key in targets and isinstance(value, (int, float)):
                mark = ("met " if check(value, targets[key]) else "MISSED ") + targets[key]
            shown = f"{value:.4g}" if isinstance(value, float) else str(value)
            rows.append((name[:-5], key, shown, mark))
    if not rows:
        print("bench: no results")
        return
    w = [max(len(r[i]) for r in rows + [("bench", "key", "value", "target")]) for i in range(4)]
    fmt = "  ".join("{:<%d}" % x for x in w)
    print(fmt.format("bench", "key", "value", "target"))
    print(fmt.format(*["-" * x for x in w]))
    for r in rows:
        print(fmt.format(*r))


if __name__ == "__main__":
    main()
