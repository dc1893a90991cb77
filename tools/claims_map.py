"""Where the paper's findings hold (docs/claims_map.md): an experiment swept over two axes
(experiments/claims_map.yaml: speech x gesture accuracy; accuracy x the confidence of
wrong answers) with the paper's comparisons in every cell. tools/report draws for each
finding a heatmap of the paired difference over replicates, marks the cells whose 95%
interval excludes 0, draws the measured recognisers as points, and writes a table of
where each finding holds.
"""
import os

import numpy as np

import plot
import readme_blocks

# The paper's findings: a title and the comparisons (comparisons.csv) that must all hold.
FINDINGS = [
    ("multi-modal beats the better single modality", ["multimodal_vs_speech", "multimodal_vs_gestures"]),
    ("theta_min 0.25 beats 0", ["theta_0_25_vs_0"]),
    ("theta_min 0.25 beats 0.75", ["theta_0_25_vs_0_75"]),
    ("RL with affordances (eta 0.3) beats RL", ["affordances_help_rl_0_3"]),
    ("IRL with affordances (eta 0.3) beats IRL", ["affordances_help_irl_0_3"]),
    ("IRL with affordances (eta 0.5) beats IRL", ["affordances_help_irl_0_5"]),
]
FIXED = {"comparison", "a", "b", "replicates", "difference", "replicate_ci95_low",
         "replicate_ci95_high", "agents_ci95_half", "a_better_replicates", "verdict"}
MAPS = {"claims_accuracy", "claims_calibration"}


def short(key):
    """'feedback.modalities.speech.recognizer.accuracy' -> 'speech accuracy'."""
    parts = key.split(".")
    if len(parts) == 5 and parts[:2] == ["feedback", "modalities"] and parts[3] == "recognizer":
        return f"{parts[2]} {parts[4].replace('_', ' ')}"
    return key


def axis_label(columns, brief=False):
    """An axis's label: 'speech accuracy', or for keys of several modalities swept
    together 'accuracy (speech and gestures)' ('accuracy' when brief)."""
    parts = [c.split(".") for c in columns]
    if len(columns) > 1 and all(len(p) == 5 and p[:2] == ["feedback", "modalities"] and
                                p[3] == "recognizer" and p[4] == parts[0][4] for p in parts):
        name = parts[0][4].replace("_", " ")
        return name if brief else f"{name} ({' and '.join(p[2] for p in parts)})"
    return short(columns[0])


def axes(rows):
    """The sweep's axes: groups of comparisons.csv's sweep columns that move together
    (keys swept together are one axis), each [columns], in the order of the columns."""
    columns = [k for k in (rows[0] if rows else {}) if k not in FIXED]
    groups = []
    for c in columns:
        for g in groups:
            pairs = {(r[g[0]], r[c]) for r in rows}
            if len(pairs) == len({p[0] for p in pairs}) == len({p[1] for p in pairs}):
                g.append(c)
                break
        else:
            groups.append([c])
    return groups


def is_map(folder):
    return os.path.basename(folder) in MAPS and len(axes(readme_blocks.read_comparisons(folder))) == 2


def _values(rows, column):
    return sorted({float(r[column]) for r in rows})


def grid(rows, comparisons):
    """(xs, ys, difference[y][x], verdict[y][x]) of a finding over the two axes: the
    smallest difference of its comparisons; 'a' where every comparison's interval lies
    above 0, 'b' where one lies below, '' otherwise; NaN and None where a cell is missing."""
    (x_col, *_), (y_col, *_) = axes(rows)
    xs, ys = _values(rows, x_col), _values(rows, y_col)
    diff = np.full((len(ys), len(xs)), np.nan)
    verdict = [[None] * len(xs) for _ in ys]
    by_cell = {}
    for r in rows:
        if r["comparison"] in comparisons:
            by_cell.setdefault((float(r[x_col]), float(r[y_col])), {})[r["comparison"]] = r
    for (x, y), found in by_cell.items():
        if set(found) != set(comparisons):
            continue
        i, j = ys.index(y), xs.index(x)
        diff[i][j] = min(float(r["difference"]) for r in found.values())
        verdicts = [r["verdict"] for r in found.values()]
        verdict[i][j] = "a" if all(v == "a" for v in verdicts) else "b" if "b" in verdicts else ""
    return xs, ys, diff, verdict


def findings(rows):
    """The FINDINGS whose comparisons the experiment holds."""
    names = {r["comparison"] for r in rows}
    return [(title, cs) for title, cs in FINDINGS if set(cs) <= names]


def measured_points(experiments):
    """The real recognisers as points of the accuracy map: per experiment that advised
    through recorded speech and gestures with recognisers other than the simulated one,
    the mean accuracy of each over its points ({label: (speech, gestures)})."""
    points = {}
    for name, (folder, rows, _) in sorted(experiments.items()):
        acc = {"speech": [], "gestures": []}
        names = {}
        for r in rows:
            for m in plot.lookup(r["metadata"], "feedback.modalities") or []:
                if not isinstance(m, dict) or m.get("name") not in acc:
                    continue
                value = plot.as_float(m.get("accuracy"))
                if value is not None and m.get("recognizer") != "simulated_recognizer":
                    acc[m["name"]].append(value)
                    names[m["name"]] = m.get("recognizer", "?")
        if acc["speech"] and acc["gestures"]:
            points[f"{name} ({names['speech']}, {names['gestures']})"] = (
                float(np.mean(acc["speech"])), float(np.mean(acc["gestures"])))
    return points


def measured_places(points):
    """measured_points() as [((speech, gestures), [labels])]: experiments that share their
    banks and recognisers lie on one another and are one place."""
    places = []
    for label, (sx, gy) in points.items():
        for place in places:
            if abs(place[0][0] - sx) < 0.0005 and abs(place[0][1] - gy) < 0.0005:
                place[1].append(label)
                break
        else:
            places.append([(sx, gy), [label]])
    return places


def _is_accuracy_map(rows):
    (x_col, *_), (y_col, *_) = axes(rows)
    return x_col.endswith("speech.recognizer.accuracy") and y_col.endswith("gestures.recognizer.accuracy")


def draw(folder, out, experiments=None):
    """One PNG of a heatmap per finding; the measured recognisers as points on the
    accuracy map."""
    import matplotlib.pyplot as plt
    from matplotlib.patches import Rectangle

    rows = readme_blocks.read_comparisons(folder)
    found = findings(rows)
    (x_col, *_), (y_col, *_) = x_axis, y_axis = axes(rows)
    points = measured_points(experiments or {}) if _is_accuracy_map(rows) else {}
    # The measured recognisers, numbered and listed under the panels.
    places = measured_places(points)
    cols = 3
    nrows = (len(found) + cols - 1) // cols
    fig, axs = plt.subplots(nrows, cols, figsize=(5.2 * cols, 4.6 * nrows), squeeze=False)
    replicates = rows[0]["replicates"] if rows else "?"
    for k, (title, comparisons) in enumerate(found):
        ax = axs[k // cols][k % cols]
        xs, ys, diff, verdict = grid(rows, comparisons)
        limit = float(np.nanmax(np.abs(diff))) if np.isfinite(diff).any() else 1.0
        dx = (xs[1] - xs[0]) if len(xs) > 1 else 0.1
        dy = (ys[1] - ys[0]) if len(ys) > 1 else 0.1
        image = ax.imshow(diff, origin="lower", cmap="RdBu", vmin=-limit, vmax=limit,
                          extent=(xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2),
                          aspect="auto")
        for i, y in enumerate(ys):
            for j, x in enumerate(xs):
                if np.isnan(diff[i][j]):
                    continue
                decided = verdict[i][j] in ("a", "b")
                ax.text(x, y, f"{diff[i][j]:+.2f}", ha="center", va="center", fontsize=7,
                        fontweight="bold" if decided else "normal",
                        color="black" if abs(diff[i][j]) < 0.6 * limit else "white")
                if decided:
                    ax.add_patch(Rectangle((x - dx / 2, y - dy / 2), dx, dy, fill=False,
                                           lw=2, ec="black" if verdict[i][j] == "a" else "tab:orange"))
        for number, ((sx, gy), _) in enumerate(places, 1):
            ax.plot(sx, gy, marker="o", ms=9, mfc="yellow", mec="black")
            ax.annotate(str(number), (sx, gy), ha="center", va="center", fontsize=6)
        ax.set_xticks(xs)
        ax.set_yticks(ys)
        ax.set_xlabel(axis_label(x_axis))
        ax.set_ylabel(axis_label(y_axis))
        ax.set_title(title, fontsize=10)
        fig.colorbar(image, ax=ax, shrink=0.8, label="paired difference of returns")
    for k in range(len(found), nrows * cols):
        axs[k // cols][k % cols].axis("off")
    fig.suptitle(f"{os.path.basename(folder)}: the difference, mean over {replicates} replicates; "
                 "framed black where its 95% interval lies above 0, orange below", fontsize=11)
    legend = "   ".join(f"{n}: speech {p[0]:.2f}, gestures {p[1]:.2f}: " + ", ".join(labels)
                           for n, (p, labels) in enumerate(places, 1))
    if legend:
        fig.text(0.01, 0.005, "measured recognisers: " + legend, fontsize=7, wrap=True)
    fig.tight_layout(rect=(0, 0.03 if legend else 0, 1, 1))
    fig.savefig(out, dpi=90)
    plt.close(fig)


def _ranges(values, all_values):
    """'>= 0.7', '0.5-0.6, 0.9' or '—': `values` (a subset of the sorted `all_values`)."""
    if not values:
        return "—"
    if values == all_values:
        return "all"
    if len(values) == 1:
        return f"{values[0]:g}"
    if values == all_values[all_values.index(values[0]):]:
        return f"≥ {values[0]:g}"
    if values == all_values[:all_values.index(values[-1]) + 1]:
        return f"≤ {values[-1]:g}"
    runs = []  # runs of neighbouring values of the grid
    for v in values:
        if runs and all_values.index(v) == all_values.index(runs[-1][-1]) + 1:
            runs[-1].append(v)
        else:
            runs.append([v])
    return ", ".join(f"{r[0]:g}–{r[-1]:g}" if len(r) > 2 else ", ".join(f"{v:g}" for v in r)
                     for r in runs)


def where(xs, ys, verdict, want, x_name, y_name):
    """The cells of verdict `want`, row by row, rows alike merged: 'gestures accuracy
    0.6-1.0: speech accuracy ≥ 0.7; ...'."""
    described = []
    for i, y in enumerate(ys):
        text = _ranges([x for j, x in enumerate(xs) if verdict[i][j] == want], xs)
        if described and described[-1][2] == text:
            described[-1][1] = y
        else:
            described.append([y, y, text])
    if all(d[2] == "—" for d in described):
        return "nowhere"
    if len(described) == 1:
        return "everywhere" if described[0][2] == "all" else f"{x_name} {described[0][2]}"
    parts = []
    for lo, hi, text in described:
        if text == "—":
            continue
        ys_text = f"{lo:g}" if lo == hi else f"{lo:g}–{hi:g}"
        parts.append(f"{y_name} {ys_text}: {x_name} {text}")
    return "; ".join(parts)


def holds_table(folder, name):
    """Markdown rows: for each finding, the cells where it holds, where it is reversed
    and where the data do not decide, and where it holds in words."""
    rows = readme_blocks.read_comparisons(folder)
    x_axis, y_axis = axes(rows)
    lines = [f"| {name}: finding | holds (cells) | reversed | undecided | where it holds |",
             "|---|---|---|---|---|"]
    for title, comparisons in findings(rows):
        xs, ys, diff, verdict = grid(rows, comparisons)
        flat = [v for row in verdict for v in row if v is not None]
        lines.append(f"| {title} | {flat.count('a')} of {len(flat)} | {flat.count('b')} "
                     f"| {flat.count('')} | {where(xs, ys, verdict, 'a', axis_label(x_axis, True), axis_label(y_axis, True))} |")
    return lines
