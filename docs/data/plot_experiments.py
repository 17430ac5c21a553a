#!/usr/bin/python3
"""Draws a comparison of bench_exploration result files per world (docs/exploration.md).

Without arguments: docs/img/exploration_2026-12-19.png from the three 2026-12-19 files beside
this script. With arguments: OUT.png NAME=FILE.json [NAME=FILE.json ...].
Usage: /usr/bin/python3 docs/data/plot_experiments.py [OUT.png NAME=FILE ...]
"""
import json, os, sys, matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
import numpy as np
HERE = os.path.dirname(os.path.abspath(__file__))
if len(sys.argv) > 2:
    out = sys.argv[1]
    cfg = [tuple(a.split('=', 1)) for a in sys.argv[2:]]
    title = None  # from the files: missions and spawn seeds per configuration
elif len(sys.argv) == 1:
    out = os.path.join(HERE, '..', 'img', 'exploration_2026-12-19.png')
    cfg = [('default', os.path.join(HERE, 'exploration_2026-12-19_default.json')),
           ('blocked_spot_on_timeout', os.path.join(HERE, 'exploration_2026-12-19_blocked_spot_on_timeout.json')),
           ('robot_radius_m 0.22', os.path.join(HERE, 'exploration_2026-12-19_robot_radius_0.22.json'))]
    title = 'bench_exploration, 28 missions per configuration (spawn seed 1), 2026-12-19'
else:
    sys.exit(__doc__.strip())
worlds=['s1','s2','medium:11','medium:12','medium:13','hard:21','hard:22']
metrics=[('victims_confirmed','victims confirmed (4 methods)'),('flip_flops','flip-flops (4 methods)'),('standstill_active_s','standstill s, controller ACTIVE (mean of 4 methods)'),('explored_fraction_at_1000s','explored fraction at 1000 s (mean)')]
runs_of = {p: json.load(open(p))['runs'] for _, p in cfg}
# Every file has both standstill counts (bench runs since 2026-12-24): the issue's
# (a goal in force, ACTIVE or RECOVERING) is drawn; else the ACTIVE-only count all have.
if all('standstill_active_s' in runs[0] for runs in runs_of.values()):
    metrics[2] = ('standstill_s', 'standstill s, ACTIVE or RECOVERING (mean of 4 methods)')
# Files made before 2026-12-24's standstill_active_s: their standstill_s counted ACTIVE only.
for runs in runs_of.values():
    for r in runs:
        r.setdefault('standstill_active_s', r['standstill_s'])
if title is None:
    n = sorted({len(r) for r in runs_of.values()})
    seeds = sorted({x['spawn_seed'] for r in runs_of.values() for x in r})
    title = 'bench_exploration, %s missions per configuration (spawn seed%s %s)' % (
        '/'.join(map(str, n)), 's' if len(seeds) > 1 else '', ', '.join(map(str, seeds)))
# the simulator's collisions: only when every file records them (bench runs since 2026-12-23)
if all('collisions' in runs_of[p][0] for _, p in cfg):
    metrics += [('collisions','simulator collisions (4 methods)'),('sim_time_s','mission sim s (mean; 1000 = budget)')]
fig,axs=plt.subplots(2,len(metrics)//2,figsize=(6*len(metrics)//2,7))
x=np.arange(len(worlds)); w=0.8/len(cfg)
for ax,(m,title_m) in zip(axs.flat,metrics):
    for i,(name,p) in enumerate(cfg):
        runs=runs_of[p]
        vals=[]
        for wd in worlds:
            v=[r[m] for r in runs if r['scenario']==wd]
            vals.append(sum(v) if m in ('victims_confirmed','flip_flops','collisions') else sum(v)/len(v))
        ax.bar(x+(i-(len(cfg)-1)/2)*w,vals,w,label=name)
    ax.set_xticks(x); ax.set_xticklabels(worlds,fontsize=8); ax.set_title(title_m,fontsize=10)
    if m=='flip_flops':
        ax.set_yscale('symlog'); ax.set_ylim(0, max(1.0, ax.get_ylim()[1]))
axs[0,0].legend(fontsize=8)
fig.suptitle(title)
fig.tight_layout(); fig.savefig(out,dpi=90)
