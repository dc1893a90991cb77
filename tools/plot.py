#!/usr/bin/python3
"""Learning curves from an irl results folder, as PNG.

Each point's per-agent returns (returns.csv) are smoothed by a trailing moving
average (the paper's "convoluted rewards"; the first episodes average what there is),
then averaged over agents with a 95% confidence band over agents (Student's t).

  tools/plot.py results/rl_vs_irl                       # every point, one figure
  tools/plot.py results/x --points rl,irl --window 20   # some points
  tools/plot.py results/x --panels affordance.eta       # one panel per value of a sweep key
  tools/plot.py results/x --x steps                     # episodes completed against time steps

Runs with Debian's /usr/bin/python3 (python3-matplotlib, python3-numpy).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def fail(message):
    print(f"plot.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def t_975(dof):
    """Two-sided 95% Student t quantile (Cornish-Fisher for dof >= 8)."""
    small = [0, 12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646]
    if dof <= 0:
        return 0.0
    if dof < 8:
        return small[dof]
    z, n = 1.959963984540054, float(dof)
    return (z + (z**3 + z) / (4 * n) + (5 * z**5 + 16 * z**3 + 3 * z) / (96 * n * n)
            + (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / (384 * n**3))


def read_returns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        fail(f"{path}: no agents")
    try:
        return np.array([[float(x) for x in r[1:]] for r in rows[1:]])
    except ValueError as e:
        fail(f"{path}: {e}")


def read_column(path, name):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or name not in rows[0]:
        fail(f"{path}: no column '{name}'")
    try:
        return np.array([float(r[name]) for r in rows])
    except ValueError as e:
        fail(f"{path}: {e}")


def smooth(returns, window):
    """Trailing moving average along episodes, per agent."""
    c = np.cumsum(returns, axis=1)
    out = np.empty_like(returns)
    for e in range(returns.shape[1]):
        lo = max(0, e - window + 1)
        total = c[:, e] - (c[:, lo - 1] if lo > 0 else 0)
        out[:, e] = total / (e - lo + 1)
    return out


def curve(returns, window):
    s = smooth(returns, window)
    n = s.shape[0]
    mean = s.mean(axis=0)
    half = t_975(n - 1) * s.std(axis=0, ddof=1) / math.sqrt(n) if n > 1 else np.zeros_like(mean)
    return mean, mean - half, mean + half


def parse_id(point):
    """'irl+feedback.theta_min=0.25' -> ('irl', {'feedback.theta_min': '0.25'})."""
    condition, values = "", {}
    for part in point.split("+"):
        if "=" in part:
            k, v = part.split("=", 1)
            values[k] = v
        else:
            condition = part
    return condition, values


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="an experiment's results folder (results/<name>)")
    ap.add_argument("--points", help="comma-separated point ids (default: all)")
    ap.add_argument("--window", type=int, default=10, help="moving-average window (default 10)")
    ap.add_argument("--panels", help="one panel per value of this sweep key")
    ap.add_argument("--out", help="PNG file (default: inside the results folder, <name>.png)")
    ap.add_argument("--title", help="figure title (default: the experiment name)")
    ap.add_argument("--x", choices=["episodes", "steps"], default="episodes",
                    help="episodes: smoothed return per episode (default); steps: episodes "
                         "completed against time steps (mean steps per episode, summed)")
    ap.add_argument("--ylim", help="y range as LOW,HIGH")
    args = ap.parse_args()

    if args.window < 1:
        fail("--window must be at least 1")
    ylim = None
    if args.ylim:
        try:
            ylim = [float(v) for v in args.ylim.split(",")]
            assert len(ylim) == 2 and ylim[0] < ylim[1]
        except (ValueError, AssertionError):
            fail(f"--ylim expects LOW,HIGH with LOW < HIGH, got '{args.ylim}'")
    root = args.results.rstrip("/")
    if not os.path.isdir(root):
        fail(f"{root}: no such results folder")
    points = sorted(d for d in os.listdir(root)
                    if not d.startswith(".") and os.path.isfile(os.path.join(root, d, "returns.csv")))
    if args.points:
        wanted = args.points.split(",")
        missing = [p for p in wanted if p not in points]
        if missing:
            fail(f"no point {', '.join(missing)} in {root}; points: {', '.join(points)}")
        points = wanted
    if not points:
        fail(f"{root}: no points with returns.csv")
    name = os.path.basename(root)

    groups = {}
    for p in points:
        condition, values = parse_id(p)
        key = values.get(args.panels, "") if args.panels else ""
        if args.panels and args.panels not in values:
            fail(f"point {p} has no sweep key {args.panels}")
        label = condition or p
        if not args.panels:
            label = p
        else:
            rest = {k: v for k, v in values.items() if k != args.panels}
            label = "+".join([condition] * bool(condition) + [f"{k}={v}" for k, v in rest.items()]) or p
        groups.setdefault(key, []).append((label, p))

    keys = sorted(groups, key=lambda k: (float(k) if k.replace(".", "", 1).lstrip("-").isdigit() else math.inf, k))
    cols = 1 if len(keys) == 1 else 2
    rows = math.ceil(len(keys) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(7 * cols, 4.5 * rows), squeeze=False,
                             sharey=args.x == "episodes")
    for ax in axes.flat[len(keys):]:
        ax.set_visible(False)
    for ax, key in zip(axes.flat, keys):
        for label, p in groups[key]:
            if args.x == "steps":
                steps = read_column(os.path.join(root, p, "curve.csv"), "steps")
                x = np.concatenate([[0], np.cumsum(steps)])
                ax.plot(x, np.arange(len(x)), label=label, linewidth=1.4)
                continue
            returns = read_returns(os.path.join(root, p, "returns.csv"))
            mean, lo, hi = curve(returns, args.window)
            x = np.arange(1, len(mean) + 1)
            line, = ax.plot(x, mean, label=f"{label} (n={returns.shape[0]})", linewidth=1.4)
            ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.2, linewidth=0)
        if args.x == "steps":
            ax.set_xlabel("time steps (mean over agents)")
            ax.set_ylabel("episodes completed")
        else:
            ax.set_xlabel("episode")
            ax.set_ylabel(f"return (moving average, window {args.window})")
        if ylim:
            ax.set_ylim(*ylim)
        if args.panels:
            ax.set_title(f"{args.panels} = {key}")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=8)
    fig.suptitle(args.title or name)
    fig.tight_layout()
    out = args.out or os.path.join(root, f"{name}.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
