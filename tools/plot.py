#!/usr/bin/python3
"""Learning curves from an irl results folder, as PNG.

Each point's per-agent returns (returns.csv or returns.npy) are smoothed by a trailing moving
average (the paper's "convoluted rewards"; the first episodes average what there is),
then averaged over agents with a 95% confidence band over agents (Student's t).

  tools/plot.py results/rl_vs_irl                       # every point, one figure
  tools/plot.py results/x --points rl,irl --window 20   # some points
  tools/plot.py results/x --panels affordance.eta       # one panel per value of a sweep key
  tools/plot.py results/x --x steps                     # episodes completed against time steps
  tools/plot.py results/thresholds --figure thresholds  # the paper's figures: thresholds,
  tools/plot.py results/modalities --figure modalities  #   modalities and a 2 x 2 panel
  tools/plot.py results/affordances --figure affordances  # per eta for affordances

A figure preset names the curves in the paper's terms (RL, IRL with theta_min,
modalities, affordances), orders them and, for affordances, draws one panel per eta.
Colours follow the condition in every figure: RL is always black, IRL with multi-modal
feedback at theta_min 0.25 always blue.

Runs with Debian's /usr/bin/python3 (python3-matplotlib, python3-numpy, python3-yaml).
"""
import argparse
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from irl_stats import mean_ci  # noqa: E402


class PlotError(Exception):
    """Bad input: the message names the file or option."""


def fail(message):
    print(f"plot.py: error: {message}", file=sys.stderr)
    sys.exit(2)


RETURNS_FILES = ("returns.csv", "returns.npy")


def returns_file(point_dir):
    """The point folder's returns file (returns.csv or returns.npy, run.returns_format),
    or None."""
    for name in RETURNS_FILES:
        path = os.path.join(point_dir, name)
        if os.path.isfile(path):
            return path
    return None


def read_returns(path):
    """returns.csv or returns.npy as an agents x episodes array; PlotError names the
    file and line."""
    if path.endswith(".npy"):
        try:
            values = np.load(path, allow_pickle=False)
        except (OSError, ValueError) as e:
            raise PlotError(f"{path}: {e}")
        if values.ndim != 2 or values.shape[0] < 1 or values.dtype.kind != "f":
            raise PlotError(f"{path}: expected a float matrix (agents, episodes), "
                            f"got {values.dtype} of shape {values.shape}")
        if not np.all(np.isfinite(values)):
            agent = int(np.argwhere(~np.isfinite(values))[0][0])
            raise PlotError(f"{path}: agent {agent}: a value is not finite")
        return values.astype(np.float64)
    try:
        with open(path, newline="") as f:
            text = f.read()
    except OSError as e:
        raise PlotError(f"{path}: {e.strerror}")
    values = _parse_returns_csv(text)
    return values if values is not None else _parse_returns_csv_line_by_line(path, text)


def _parse_returns_csv(text):
    """The fast path: the agents x episodes array, or None if anything is off (then
    _parse_returns_csv_line_by_line names the fault)."""
    lines = text.splitlines()
    if not lines or not lines[0].startswith("agent,"):
        return None
    return numeric_table(lines, first_column=1)


def numeric_table(lines, first_column=0):
    """The rows after the header line as a float matrix of the columns from first_column
    on, or None unless every row has the header's fields and every value is a finite
    number (the caller's line-by-line parser then names the fault). For the tables irl
    writes: one record a line, unquoted; numpy parses them at C speed."""
    fields = lines[0].count(",") + 1
    if len(lines) < 2 or first_column >= fields:
        return None
    if any(line.count(",") != fields - 1 for line in lines[1:]):
        return None
    try:
        values = np.loadtxt(lines[1:], delimiter=",", ndmin=2, usecols=range(first_column, fields),
                            dtype=np.float64)
    except (ValueError, IndexError):
        return None
    if values.shape != (len(lines) - 1, fields - first_column) or not np.all(np.isfinite(values)):
        return None
    return values


def _parse_returns_csv_line_by_line(path, text):
    """The slow path, for a table the fast one refused: the array, or PlotError naming
    the file and line of the first fault."""
    rows = list(csv.reader(text.splitlines()))
    if len(rows) < 2:
        raise PlotError(f"{path}: no agents")
    header = rows[0]
    if not header or header[0] != "agent" or len(header) < 2:
        raise PlotError(f"{path}:1: expected a header 'agent,1,2,...'")
    values = []
    for number, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise PlotError(f"{path}:{number}: {len(r)} fields, the header has {len(header)}")
        try:
            row = [float(x) for x in r[1:]]
        except ValueError as e:
            raise PlotError(f"{path}:{number}: {e}")
        if not all(math.isfinite(v) for v in row):
            raise PlotError(f"{path}:{number}: a value is not finite")
        values.append(row)
    return np.array(values)


def read_column(path, name):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise PlotError(f"{path}: {e.strerror}")
    if not rows or name not in rows[0]:
        raise PlotError(f"{path}: no column '{name}'")
    try:
        return np.array([float(r[name]) for r in rows])
    except (ValueError, TypeError) as e:
        raise PlotError(f"{path}: {e}")


def smooth(returns, window):
    """Trailing moving average along episodes, per agent."""
    c = np.concatenate([np.zeros((returns.shape[0], 1)), np.cumsum(returns, axis=1)], axis=1)
    high = np.arange(1, returns.shape[1] + 1)      # episode e's window is (low, high]
    low = np.maximum(0, high - window)
    return (c[:, high] - c[:, low]) / (high - low)


def curve(returns, window):
    return mean_ci(smooth(returns, window), axis=0)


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


def replicate_family(point):
    """'irl+replicate=3' -> 'irl': the point of which it is a replicate (itself if none)."""
    return "+".join(part for part in point.split("+") if not part.startswith("replicate="))


def families(points):
    """The points grouped by replicate_family, in the order they first appear."""
    out = {}
    for p in points:
        out.setdefault(replicate_family(p), []).append(p)
    return out


_point_curves = {}


def point_curve(path, window, returns=None):
    """curve() of a returns file and its number of agents, computed once per process for
    each file and window (tools/report draws a point in two figures and tabulates it);
    returns, when the caller has read the file already. The arrays are read-only."""
    key = (os.path.abspath(path), window)
    if key not in _point_curves:
        if returns is None:
            returns = read_returns(path)
        arrays = curve(returns, window)
        for a in arrays:
            a.setflags(write=False)
        _point_curves[key] = arrays + (returns.shape[0],)
    return _point_curves[key]


def replicate_curve(root, members, window):
    """Mean curve over the replicates' mean curves, with a 95% Student-t band over the
    replicates (for one point, its band over agents) and the number of agents."""
    curves = [point_curve(returns_file(os.path.join(root, q)), window) for q in members]
    agents = curves[-1][3]
    if len(curves) == 1:
        return curves[0]
    return mean_ci(np.array([c[0] for c in curves]), axis=0) + (agents,)


# libyaml's loader where python3-yaml has it (Debian's does): the pure-Python one took
# most of a report's time (257 metadata files, 2.4 of its 3 s on the reduced paper run).
BASE_LOADER = getattr(yaml, "CBaseLoader", yaml.BaseLoader)


def read_yaml(path):
    """The file (config.yaml, metadata.yaml) as nested dicts and lists of strings, as
    written (no number or boolean conversion); {} if it is missing or not a mapping.
    Damaged YAML is a PlotError naming the file and line."""
    try:
        with open(path) as f:
            text = f.read()
    except OSError:
        return {}
    try:
        value = yaml.load(text, Loader=BASE_LOADER)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{path}:{mark.line + 1}" if mark is not None else path
        raise PlotError(f"{where}: not YAML: {getattr(e, 'problem', None) or e}")
    return value if isinstance(value, dict) else {}


def lookup(tree, dotted, default=None):
    for part in dotted.split("."):
        if not isinstance(tree, dict) or part not in tree:
            return default
        tree = tree[part]
    return tree


def as_float(text, default=None):
    try:
        return float(text)
    except (TypeError, ValueError):
        return default


# --- Figure presets ------------------------------------------------------------------

# One colour per condition across all figures; IRL with multi-modal feedback at
# theta_min 0.25 is the same condition in all three experiments.
COLOURS = {
    "rl": "black",
    "irl": "tab:blue",
    "theta=0": "tab:orange",
    "theta=0.25": "tab:blue",
    "theta=0.5": "tab:green",
    "theta=0.75": "tab:red",
    "speech": "tab:purple",
    "gestures": "tab:brown",
    "multimodal": "tab:blue",
    "rl_affordances": "darkgoldenrod",
    "irl_affordances": "deeppink",
}
TAB10 = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink",
         "tab:gray", "tab:olive", "tab:cyan"]
EXTRA_COLOURS = ["navy", "darkred", "teal", "darkviolet", "saddlebrown", "olive", "crimson"]
DASHED = {"rl_affordances", "irl_affordances"}


def theta_of(condition, config):
    """theta_min of an IRL point: from its resolved config, else from 'irl_theta_0_25'."""
    theta = as_float(lookup(config, "feedback.theta_min"))
    if theta is None:
        m = re.fullmatch(r"irl_theta_(\d+)(?:[._](\d+))?", condition)
        if m:
            theta = float(m.group(1) + "." + (m.group(2) or "0"))
    return theta


def is_rl(condition, config):
    probability = as_float(lookup(config, "feedback.probability"))
    return condition == "rl" or probability == 0.0


def describe_thresholds(condition, config):
    if is_rl(condition, config):
        return "RL", "rl", (0, 0.0)
    theta = theta_of(condition, config)
    if theta is None:
        return condition, condition, (2, 0.0)
    return f"IRL, θ_min = {theta:g}", f"theta={theta:g}", (1, theta)


MODALITY_LABELS = {"rl": "RL", "speech": "IRL, speech", "gestures": "IRL, gestures",
                   "multimodal": "IRL, multi-modal (speech + gestures)"}
AFFORDANCE_LABELS = {"rl": "RL", "irl": "IRL", "rl_affordances": "RL + affordances",
                     "irl_affordances": "IRL + affordances"}


def describe_by_name(labels):
    order = list(labels)

    def describe(condition, config):
        key = "rl" if is_rl(condition, config) and condition not in labels else condition
        rank = order.index(key) if key in order else len(order)
        return labels.get(key, condition), key, (rank, 0.0)
    return describe


def common_theta(root, points):
    """' (θ_min = X)' if every IRL point has the same theta_min, else ''."""
    thetas = set()
    for p in points:
        condition, config = parse_id(p)[0], read_yaml(os.path.join(root, p, "config.yaml"))
        if not is_rl(condition, config):
            thetas.add(theta_of(condition, config))
    return f" (θ_min = {thetas.pop():g})" if len(thetas) == 1 and None not in thetas else ""


FIGURES = {
    "thresholds": {
        "describe": describe_thresholds, "panels": None,
        "title": lambda root, points: "Confidence threshold: RL and IRL with multi-modal feedback",
    },
    "modalities": {
        "describe": describe_by_name(MODALITY_LABELS), "panels": None,
        "title": lambda root, points: (
            "Modalities: RL and IRL with speech, gestures or both" + common_theta(root, points)),
    },
    "affordances": {
        "describe": describe_by_name(AFFORDANCE_LABELS), "panels": "affordance.eta",
        "panel_title": lambda key, value: f"η = {value}  (affordance availability)",
        "title": lambda root, points: (
            "Contextual affordances: RL and IRL without and with them" + common_theta(root, points)),
    },
}


def figure_of(name):
    """The paper's figure that an experiment named `name` draws: its own name's, or, for a
    name such as thresholds_teacher (experiments/paper_protocol.yaml), the figure its
    name begins with; None for any other experiment."""
    for figure in FIGURES:
        if name == figure or name.startswith(figure + "_"):
            return figure
    return None


def list_points(root):
    return sorted(d for d in os.listdir(root)
                  if not d.startswith(".") and returns_file(os.path.join(root, d)))


def curve_range(root, points, window):
    """Lowest band edge and highest band edge over the points' smoothed curves."""
    lo, hi = math.inf, -math.inf
    for members in families(points).values():
        _, low, high, _ = replicate_curve(root, members, window)
        lo, hi = min(lo, low.min()), max(hi, high.max())
    return lo, hi


def draw(results, points=None, window=10, panels=None, out=None, title=None, x="episodes",
         ylim=None, figure=None):
    """Draws the figure and returns the PNG's path; PlotError on bad input."""
    if window < 1:
        raise PlotError("--window must be at least 1")
    preset = None
    if figure is not None:
        if figure not in FIGURES:
            raise PlotError(f"no figure '{figure}'; known: {', '.join(FIGURES)}")
        preset = FIGURES[figure]
        if panels is None:
            panels = preset["panels"]
    root = results.rstrip("/") or "/"
    if not os.path.isdir(root):
        raise PlotError(f"{root}: no such results folder")
    available = list_points(root)
    if points:
        missing = [p for p in points if p not in available]
        if missing:
            raise PlotError(f"no point {', '.join(missing)} in {root}; points: {', '.join(available)}")
    else:
        points = available
    if not points:
        raise PlotError(f"{root}: no points with returns.csv or returns.npy")
    name = os.path.basename(os.path.abspath(root))

    # (label, point, colour key, sort key) per panel
    # Replicates of a point are drawn as one curve: the mean over replicates, banded
    # over replicates.
    members_of = families(points)
    replicated = max(len(m) for m in members_of.values()) > 1
    groups = {}
    for p, members in members_of.items():
        condition, values = parse_id(p)
        config_point = members[0]
        if panels and panels not in values:
            raise PlotError(f"point {p} has no sweep key {panels}")
        key = values.get(panels, "") if panels else ""
        if preset:
            label, colour_key, order = preset["describe"](condition, read_yaml(os.path.join(root, config_point, "config.yaml")))
        else:
            rest = {k: v for k, v in values.items() if k != panels}
            label = p if not panels else (
                "+".join([condition] * bool(condition) + [f"{k}={v}" for k, v in rest.items()]) or p)
            colour_key, order = condition or p, (0, 0.0)
        groups.setdefault(key, []).append((label, p, colour_key, order))
    if preset:
        for members in groups.values():
            members.sort(key=lambda m: m[3])

    # Conditions without a colour of their own take the default cycle's colours that the
    # figure's known conditions leave free.
    keys_shown = [m[2] for members in groups.values() for m in members]
    taken = {COLOURS[k] for k in keys_shown if k in COLOURS}
    spare = iter([c for c in TAB10 if c not in taken] + EXTRA_COLOURS * 20)
    colours = dict(COLOURS)
    for colour_key in keys_shown:
        if colour_key not in colours:
            colours[colour_key] = next(spare)

    keys = sorted(groups, key=lambda k: (float(k) if k.replace(".", "", 1).lstrip("-").isdigit() else math.inf, k))
    cols = 1 if len(keys) == 1 else 2
    rows = math.ceil(len(keys) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(7 * cols, 4.5 * rows + (0.4 if preset else 0)),
                             squeeze=False, sharey=x == "episodes", sharex=True)
    for ax in axes.flat[len(keys):]:
        ax.set_visible(False)
    agents = set()
    for i, (ax, key) in enumerate(zip(axes.flat, keys)):
        for label, p, colour_key, _ in groups[key]:
            style = {"color": colours[colour_key], "linewidth": 1.4,
                     "linestyle": "--" if colour_key in DASHED else "-"}
            if x == "steps":
                steps = read_column(os.path.join(root, members_of[p][0], "curve.csv"), "steps")
                xs = np.concatenate([[0], np.cumsum(steps)])
                ax.plot(xs, np.arange(len(xs)), label=label, **style)
                continue
            mean, lo, hi, n_agents = replicate_curve(root, members_of[p], window)
            agents.add(n_agents)
            xs = np.arange(1, len(mean) + 1)
            count = f"n={n_agents}" + (f" x {len(members_of[p])} replicates" if replicated else "")
            ax.plot(xs, mean, label=label if preset else f"{label} ({count})", **style)
            ax.fill_between(xs, lo, hi, color=style["color"], alpha=0.2, linewidth=0)
        first_column, bottom_row = i % cols == 0, i + cols >= len(keys)
        if x == "steps":
            ax.set_xlabel("time steps (mean over agents)")
            ax.set_ylabel("episodes completed")
        else:
            if bottom_row:
                ax.set_xlabel("episode")
            if first_column:
                ax.set_ylabel(f"return (moving average, window {window})")
        if ylim:
            ax.set_ylim(*ylim)
        if panels:
            ax.set_title(preset["panel_title"](panels, key) if preset and "panel_title" in preset
                         else f"{panels} = {key}")
        ax.grid(alpha=0.3)
        ax.legend(loc="best" if preset else "lower right", fontsize=8)
    for ax in axes.flat:
        ax.xaxis.set_tick_params(labelbottom=True)
    heading = title or (preset["title"](root, points) if preset else name)
    if preset and x == "episodes":
        n = ", ".join(str(a) for a in sorted(agents))
        reps = max(len(m) for m in members_of.values())
        heading += (f"\nmean over {n} agents of each agent's moving-average return (window {window})"
                    + (f"\nthen averaged over {reps} replicates (each its own bank draw, "
                       "recognisers and agents)" if replicated else "")
                    + ("; " if cols > 1 else "\n")
                    + ("bands: 95% confidence intervals over replicates" if replicated
                       else "bands: 95% confidence intervals over agents"))
    fig.suptitle(heading, fontsize=11 if preset else None)
    fig.tight_layout()
    out = out or os.path.join(root, f"{name}.png")
    tmp = out + ".tmp.png"
    try:
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, out)
    except OSError as e:
        raise PlotError(f"{out}: {e.strerror}")
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="an experiment's results folder (results/<name>)")
    ap.add_argument("--points", help="comma-separated point ids (default: all)")
    ap.add_argument("--window", type=int, default=10, help="moving-average window (default 10)")
    ap.add_argument("--panels", help="one panel per value of this sweep key")
    ap.add_argument("--figure", choices=sorted(FIGURES),
                    help="one of the paper's figures: labels, order, colours and panels for it")
    ap.add_argument("--out", help="PNG file (default: inside the results folder, <name>.png)")
    ap.add_argument("--title", help="figure title (default: the experiment name or the figure's)")
    ap.add_argument("--x", choices=["episodes", "steps"], default="episodes",
                    help="episodes: smoothed return per episode (default); steps: episodes "
                         "completed against time steps (mean steps per episode, summed)")
    ap.add_argument("--ylim", help="y range as LOW,HIGH")
    args = ap.parse_args()

    ylim = None
    if args.ylim:
        try:
            ylim = [float(v) for v in args.ylim.split(",")]
            assert len(ylim) == 2 and ylim[0] < ylim[1]
        except (ValueError, AssertionError):
            fail(f"--ylim expects LOW,HIGH with LOW < HIGH, got '{args.ylim}'")
    try:
        out = draw(args.results, points=args.points.split(",") if args.points else None,
                   window=args.window, panels=args.panels, out=args.out, title=args.title,
                   x=args.x, ylim=ylim, figure=args.figure)
    except PlotError as e:
        fail(str(e))
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
