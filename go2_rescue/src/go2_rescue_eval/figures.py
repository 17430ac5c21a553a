"""Figures of a study (PNG + PDF, matplotlib's Agg backend): completion and victim recovery
with intervals, mission time and path length distributions, one trajectory overlay per
scenario, and (issue 14) the exploration and victim curves when result files carry them."""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402
from scipy import stats as sps  # noqa: E402

COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
           "#7f7f7f", "#bcbd22", "#17becf"]


def _save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for ext in ("png", "pdf"):
        p = os.path.join(out_dir, "%s.%s" % (name, ext))
        fig.savefig(p, dpi=130, bbox_inches="tight")
        paths.append(p)
    plt.close(fig)
    return paths


def _err(v, lo, hi):
    """Error bar lengths; 0 where undefined or (rounding) negative."""
    return [np.clip(np.nan_to_num(v - lo), 0, None), np.clip(np.nan_to_num(hi - v), 0, None)]


def _colour(methods):
    return {m: COLOURS[i % len(COLOURS)] for i, m in enumerate(methods)}


def completion_victims(summary, methods, out_dir):
    scens = list(dict.fromkeys(summary["scenario"]))
    col = _colour(methods)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(scens))
    for i, m in enumerate(methods):
        rows = [summary[(summary["scenario"] == s) & (summary["method"] == m)] for s in scens]
        def get(r, c):
            return float(r[c].iloc[0]) if len(r) else float("nan")
        rate = np.array([get(r, "completion_rate") for r in rows]) * 100
        lo = np.array([get(r, "completion_lo") for r in rows]) * 100
        hi = np.array([get(r, "completion_hi") for r in rows]) * 100
        axes[0].bar(x + (i - (len(methods) - 1) / 2) * width, rate, width, color=col[m], label=m,
                    yerr=_err(rate, lo, hi), capsize=3)
        vm = np.array([get(r, "victims_confirmed_mean") for r in rows])
        vlo = np.array([get(r, "victims_confirmed_lo") for r in rows])
        vhi = np.array([get(r, "victims_confirmed_hi") for r in rows])
        axes[1].bar(x + (i - (len(methods) - 1) / 2) * width, vm, width, color=col[m], label=m,
                    yerr=_err(vm, vlo, vhi), capsize=3)
    for ax, title, ylabel in ((axes[0], "Completion (Wilson 95 % CI)", "completed runs [%]"),
                              (axes[1], "Victim recovery (bootstrap 95 % CI)", "confirmed victims per run")):
        ax.set_xticks(x)
        ax.set_xticklabels(scens)
        ax.set_title(title)
        ax.set_ylabel(ylabel)
        ax.grid(axis="y", alpha=0.3)
    axes[0].set_ylim(0, 105)
    axes[1].legend(fontsize=8, loc="best")
    return _save(fig, out_dir, "completion_victims")


def distributions(df, methods, out_dir):
    done = df[df["status"] == "done"]
    scens = list(dict.fromkeys(df["scenario"]))
    col = _colour(methods)
    fig, axes = plt.subplots(2, len(scens), figsize=(4.2 * len(scens), 6.5), squeeze=False)
    rng = np.random.default_rng(0)  # jitter of the dots only
    for j, s in enumerate(scens):
        for i, (metric, label) in enumerate((("mission_time_s", "mission time [s]"),
                                             ("path_length_m", "path length [m]"))):
            ax = axes[i][j]
            data = [done[(done["scenario"] == s) & (done["method"] == m)][metric].dropna().astype(float).values
                    for m in methods]
            ax.boxplot([d if len(d) else [np.nan] for d in data], labels=methods, showfliers=False)
            for k, (m, d) in enumerate(zip(methods, data)):
                ax.scatter(k + 1 + rng.uniform(-0.15, 0.15, len(d)), d, s=10, color=col[m], alpha=0.7, zorder=3)
            ax.set_ylabel(label)
            ax.set_title(s)
            ax.grid(axis="y", alpha=0.3)
    return _save(fig, out_dir, "distributions")


def _draw_scenario(ax, scenario_path):
    with open(scenario_path) as f:
        sc = yaml.safe_load(f)
    for w in sc.get("walls") or []:
        (x0, y0), (x1, y1) = w["from"], w["to"]
        t = float(w.get("thickness", 0.15))
        dx, dy = x1 - x0, y1 - y0
        L = math.hypot(dx, dy)
        ux, uy = dx / L, dy / L
        nx, ny = -uy * t / 2, ux * t / 2
        ex, ey = ux * t / 2, uy * t / 2  # the box is length + thickness long
        pts = [(x0 - ex + nx, y0 - ey + ny), (x1 + ex + nx, y1 + ey + ny),
               (x1 + ex - nx, y1 + ey - ny), (x0 - ex - nx, y0 - ey - ny)]
        ax.add_patch(Polygon(pts, closed=True, color="0.25", lw=0))
    for b in sc.get("boxes") or []:
        cx, cy = b["centre"][0], b["centre"][1]
        sx, sy = b["size"][0], b["size"][1]
        yaw = float(b.get("yaw", 0.0))
        r = Rectangle((cx - sx / 2, cy - sy / 2), sx, sy, color="0.65", lw=0)
        r.set_transform(matplotlib.transforms.Affine2D().rotate_around(cx, cy, yaw) + ax.transData)
        ax.add_patch(r)
    for c in sc.get("cylinders") or []:
        ax.add_patch(Circle((c["centre"][0], c["centre"][1]), c["radius"], color="0.55", lw=0))
    for rb in sc.get("rubble") or []:
        (x0, y0), (x1, y1) = rb["region"]["min"], rb["region"]["max"]
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, hatch="xx", color="0.6", lw=0.5))
    for d in sc.get("distractors") or []:
        ax.plot(d["position"][0], d["position"][1], "x", color="darkorange", ms=8, mew=2)
    vx = [v["position"][0] for v in sc.get("victims") or []]
    vy = [v["position"][1] for v in sc.get("victims") or []]
    ax.plot(vx, vy, "*", color="red", ms=16, mec="k", label="victim", zorder=5)
    e = sc.get("extent") or {}
    if e:
        ax.set_xlim(e["min"][0] - 0.5, e["max"][0] + 0.5)
        ax.set_ylim(e["min"][1] - 0.5, e["max"][1] + 0.5)
    ax.set_aspect("equal")


def trajectories(df, docs, scenario_paths, methods, out_dir):
    """Per scenario: the lowest run k for which every method has a trajectory; all methods
    of that run started from the same pose (paired seeds). Returns [(scenario, run, paths)]."""
    done = df[df["status"] == "done"]
    col = _colour(methods)
    out = []
    for s, path in scenario_paths.items():
        sdf = done[done["scenario"] == s]
        runs = sorted(set(sdf["run"]))
        have = lambda k, m: bool(docs.get((s, m, k), {}).get("trajectory"))  # noqa: E731
        full = [k for k in runs if all(have(k, m) for m in methods)]
        partial = [k for k in runs if any(have(k, m) for m in methods)]
        if not (full or partial):
            continue
        k = (full or partial)[0]
        fig, ax = plt.subplots(figsize=(8, 6))
        _draw_scenario(ax, path)
        start = None
        for m in methods:
            doc = docs.get((s, m, k))
            if not doc or not doc.get("trajectory"):
                continue
            tr = np.array(doc["trajectory"], dtype=float)
            ax.plot(tr[:, 1], tr[:, 2], color=col[m], lw=1.6, label="%s (%s)" % (m, doc["outcome"]), zorder=4)
            sp = doc.get("start_pose") or {}
            start = (sp.get("x", tr[0, 1]), sp.get("y", tr[0, 2]))
        if start:
            ax.plot(*start, "^", color="k", ms=10, label="start", zorder=6)
        ax.set_title("%s, run %d (same start for every method)" % (s, k))
        ax.legend(fontsize=8, loc="best")
        out.append((s, k, _save(fig, out_dir, "trajectories_%s" % s)))
    return out


def _curve_on_grid(doc, key, grid):
    c = doc.get("curves") or {}
    t = np.asarray(c.get("t", []), dtype=float)
    v = np.asarray(c.get(key, []), dtype=float)
    if t.size == 0:
        return None
    # before the first sample: the first value; after the mission ended: held at its last value
    return np.interp(grid, t, v, left=v[0], right=v[-1])


def curves(df, docs, methods, out_dir):
    """Issue 14: per scenario, explored area and victims confirmed against mission time,
    the mean over runs with a 95 % band (t interval of the mean), one line per method.
    Only scenarios where some result has `curves`. Returns [(scenario, paths)]."""
    col = _colour(methods)
    out = []
    for s in dict.fromkeys(df["scenario"]):
        sdocs = {m: [d for (sc, mm, _), d in sorted(docs.items(), key=lambda kv: kv[0][2])
                     if sc == s and mm == m and d.get("curves") and d["curves"].get("t")] for m in methods}
        if not any(sdocs.values()):
            continue
        t_end = max(max(d["curves"]["t"]) for ds in sdocs.values() for d in ds)
        grid = np.linspace(0.0, t_end, 400)
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for ax, key, label in ((axes[0], "explored_m2", "explored area [m²]"),
                               (axes[1], "victims", "victims confirmed")):
            for m in methods:
                ys = [y for y in (_curve_on_grid(d, key, grid) for d in sdocs[m]) if y is not None]
                if not ys:
                    continue
                Y = np.vstack(ys)
                mean = Y.mean(axis=0)
                ax.plot(grid, mean, color=col[m], label="%s (n=%d)" % (m, len(ys)))
                if len(ys) > 1:
                    half = sps.t.ppf(0.975, len(ys) - 1) * Y.std(axis=0, ddof=1) / math.sqrt(len(ys))
                    # both curves are counts/areas: the band is clipped at zero
                    ax.fill_between(grid, np.clip(mean - half, 0, None), mean + half, color=col[m], alpha=0.2, lw=0)
            ax.set_xlabel("mission time [s]")
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
        axes[0].set_title("%s: explored area (mean, 95 %% band)" % s)
        axes[1].set_title("%s: victims confirmed (mean, 95 %% band)" % s)
        axes[0].legend(fontsize=8)
        out.append((s, _save(fig, out_dir, "curves_%s" % s)))
    return out
