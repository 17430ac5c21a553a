#!/usr/bin/python3
"""Compares two bench_exploration result files (build/bench/exploration.json or the copies in
docs/data/): the aggregates docs/exploration.md reports per experiment, then every mission whose
outcome, time, path, victims, flip-flops, standstill or collisions differ. A file made before
2026-12-24 (no standstill_active_s) has standstill_s with the controller ACTIVE only: it is
compared as standstill_active_s, its standstill_s is 'not recorded'.

Usage: /usr/bin/python3 docs/data/compare_bench.py BASE.json EXPERIMENT.json
"""
import json
import sys


def load(path):
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"compare_bench: {path}: {e}")
    if 'runs' not in d:
        sys.exit(f"compare_bench: {path}: no 'runs' (not a bench_exploration result)")
    for r in d['runs']:
        # Made before standstill_active_s existed: their standstill_s counted ACTIVE only.
        if 'standstill_active_s' not in r:
            r['standstill_active_s'] = r['standstill_s']
            r['standstill_s'] = None
            r['stalled_s'] = None  # the part of that standstill_s: not comparable either
    return d


def key(r):
    return (r['scenario'], r['method'], r['spawn_seed'])


def aggregates(d):
    runs = d['runs']
    n = len(runs)
    col = [r.get('collisions') for r in runs]
    return {
        'missions': n,
        'flip_flops': sum(r['flip_flops'] for r in runs),
        'standstill_s (mean)': (sum(r['standstill_s'] for r in runs) / n
                                if all(r['standstill_s'] is not None for r in runs)
                                else 'not recorded'),
        'standstill_active_s (mean)': sum(r['standstill_active_s'] for r in runs) / n,
        'stalled_s (mean)': (sum(r['stalled_s'] or 0 for r in runs) / n
                             if all('stalled_s' in r and r['stalled_s'] is not None for r in runs)
                             else 'not recorded'),
        'explored fraction (mean)': sum(r['explored_fraction_at_1000s'] or 0 for r in runs) / n,
        'victims': f"{sum(r['victims_confirmed'] for r in runs)}/{sum(r['victims_total'] for r in runs)}",
        'false confirmations': sum(r['false_confirmations'] for r in runs),
        'EXPLORED or COMPLETED': sum(r['outcome'] in ('EXPLORED', 'COMPLETED') for r in runs),
        'falls': sum(r['falls'] for r in runs),
        'collisions': sum(col) if all(c is not None for c in col) else 'not recorded',
        'path m (sum)': sum(r['path_length_m'] for r in runs),
        'sim s (sum)': sum(r['sim_time_s'] for r in runs),
        'overrides': d.get('overrides', []),
    }


def fmt(v):
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip())
    a, b = load(sys.argv[1]), load(sys.argv[2])
    ga, gb = aggregates(a), aggregates(b)
    print(f"{'metric':28} {'base':>14} {'experiment':>14}")
    for k in ga:
        print(f"{k:28} {fmt(ga[k]):>14} {fmt(gb[k]):>14}")
    ra = {key(r): r for r in a['runs']}
    rb = {key(r): r for r in b['runs']}
    fields = ['outcome', 'sim_time_s', 'path_length_m', 'victims_confirmed', 'flip_flops',
              'standstill_s', 'standstill_active_s', 'collisions', 'falls']
    changed = []
    print("\nmissions (base -> experiment), changed only:")
    for k in sorted(set(ra) | set(rb)):
        x, y = ra.get(k), rb.get(k)
        if x is None or y is None:
            print(f"  {k}: only in {'experiment' if x is None else 'base'}")
            continue
        # a field the base file does not record (older bench) is not a change
        diff = [f for f in fields
                if f in x and x.get(f) is not None and y.get(f) is not None and x.get(f) != y.get(f)]
        if not diff:
            continue
        changed.append(f"{k[0]}_{k[1]}".replace(':', '_'))
        parts = []
        for f in diff:
            vx, vy = x.get(f), y.get(f)
            if isinstance(vx, float) or isinstance(vy, float):
                parts.append(f"{f} {vx if vx is None else round(vx, 1)} -> {vy if vy is None else round(vy, 1)}")
            else:
                parts.append(f"{f} {vx} -> {vy}")
        print(f"  {k[0]} {k[1]} seed {k[2]}: " + ", ".join(parts))
    print(f"\n{len(changed)} of {len(rb)} missions changed: {', '.join(changed)}")


if __name__ == '__main__':
    main()
