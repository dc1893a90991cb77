"""The result tables of the README and of docs/, written by
`tools/report ROOT --readme README.md docs/*.md` between markers and checked by
`tools/report ROOT --check-readme README.md docs/*.md` (status 1 and a diff when they
differ from what the results give).

A block is the text between a line `<!-- report:NAME ... -->` and the line
`<!-- /report:NAME -->`; NAME is one of BLOCKS, and a block may be in any of the files
given. Everything outside the blocks is left as it is. Numbers inside the blocks come
only from the results folder, so files whose blocks pass the check show what a run at
their settings produces. The provenance block, in whichever file holds it, says for
the blocks of every file where their tables were made (see check()).
"""
import csv
import difflib
import functools
import os
import re

import numpy as np

import plot
from irl_stats import mean_ci

BLOCK = re.compile(r"(^<!-- report:([a-z_]+)\b[^\n]*-->\n)(.*?)(^<!-- /report:\2 -->$)",
                   re.M | re.S)
PAPER = ["thresholds", "modalities", "affordances"]
# The same three under the paper's protocol, one teacher per replicate
# (experiments/paper_protocol.yaml; docs/feedback.md, "The teacher split").
PROTOCOL = [name + "_teacher" for name in PAPER]


class BlockError(Exception):
    """A block that the results cannot fill: the message says which and why."""


class Row(str):
    """A line of a block that says which of its cells depend on a bank whose makers'
    versions are recorded (the speech bank: espeak-ng and sox speak the same text a
    little differently from one release to the next). `made` is the set of those cells'
    indices (cells counted from 0 between the `|`); empty for a row that no such bank
    touches. On another release, --check-readme compares every other cell exactly."""

    def __new__(cls, text, made=()):
        row = super().__new__(cls, text)
        row.made = frozenset(made)
        return row


def _banks(metadata):
    """{modality: bank manifest} that a point was advised through (its metadata.yaml's
    feedback.modalities; a point without feedback, such as RL, has none)."""
    modalities = plot.lookup(metadata, "feedback.modalities") or []
    return {m.get("name", "?"): m["bank"] for m in modalities
            if isinstance(m, dict) and isinstance(m.get("bank"), str)}


def _bank_dir(manifest, roots):
    """The folder of a bank manifest named in a config, looked up from each of `roots`
    (the folder irl ran in is not recorded: the current folder, then the results
    root's parents)."""
    for base in roots:
        path = os.path.join(base, manifest)
        if os.path.isfile(path):
            return os.path.dirname(os.path.abspath(path))
    return None


@functools.lru_cache(maxsize=None)
def _made_bank(folder):
    """True for a bank made by tools that differ per release (a speech bank: it has a
    provenance.yaml, or the speech manifest's voice_family column)."""
    if folder is None:
        return False
    if os.path.isfile(os.path.join(folder, "provenance.yaml")):
        return True
    try:
        with open(os.path.join(folder, "manifest.csv"), encoding="utf-8", errors="replace") as f:
            return "voice_family" in f.readline()
    except OSError:
        return False


def _roots(experiments):
    roots = [os.getcwd()]
    for folder, _, _ in experiments.values():
        parent = os.path.dirname(os.path.abspath(folder))
        while parent not in roots and parent != os.path.dirname(parent):
            roots.append(parent)
            parent = os.path.dirname(parent)
    return roots


def depends_on_made_bank(metadata, roots):
    return any(_made_bank(_bank_dir(b, roots)) for b in _banks(metadata).values())


def _share(values):
    values = [v for v in values if v is not None]
    return "—" if not values else f"{np.mean(values):.3f}"


def families(rows, describe, roots=None):
    """Per point without its replicate: label, replicates, return over replicates (mean
    and 95% interval over replicates; over agents when there is one), the mean half
    width over agents, mean rates and the recognisers' accuracies."""
    by_point = {r["point"]: r for r in rows}
    out = []
    for family, members in plot.families([r["point"] for r in rows]).items():
        reps = [by_point[p] for p in members]
        means = [r["return"][0] for r in reps]
        if len(reps) > 1:
            mean, low, high = mean_ci(means)
        else:
            mean, low, high = reps[0]["return"]
        accuracy = {}
        for r in reps:
            for m in plot.lookup(r["metadata"], "feedback.modalities") or []:
                if isinstance(m, dict) and plot.as_float(m.get("accuracy")) is not None:
                    key = (m.get("name", "?"), m.get("recognizer", "?"), m.get("test_recordings"))
                    accuracy.setdefault(key, []).append(plot.as_float(m.get("accuracy")))
        out.append({
            "family": family, "label": describe(reps[0]) if describe else family,
            "replicates": len(reps), "mean": mean, "low": low, "high": high,
            "agents_half": float(np.mean([(r["return"][2] - r["return"][1]) / 2 for r in reps])),
            "min": min(means), "max": max(means),
            "success": _share([r["success"] for r in reps]),
            "failure": _share([r["failure"] for r in reps]),
            "steps": _share([r["steps"] for r in reps]),
            "accepted": _share([r["accepted"] for r in reps]),
            "correct": _share([r["correct"] for r in reps]),
            "eta": plot.lookup(reps[0]["config"], "affordance.eta"),
            "accuracy": accuracy,
            "made": roots is not None and any(depends_on_made_bank(r["metadata"], roots) for r in reps),
        })
    return out


def _require(experiments, name, block):
    if name not in experiments:
        raise BlockError(f"block '{block}' needs the experiment '{name}', which the results "
                         f"root does not hold (it has: {', '.join(sorted(experiments)) or 'none'})")
    return experiments[name]


def block_paper(experiments, names=PAPER, block="paper"):
    lines = ["| experiment | point | return, last 100: mean [95% CI over replicates] "
             "| 95% CI over agents, half width | replicate means: min, max | success "
             "| advice accepted / offered | correct / accepted |",
             "|---|---|---|---|---|---|---|---|"]
    roots = _roots(experiments)
    for name in names:
        folder, rows, describe = _require(experiments, name, block)
        previous_eta = None
        for f in families(rows, describe, roots):
            label = f["label"]
            if name.startswith("affordances"):
                eta = f["eta"]
                label = f"η = {eta}: {label}" if eta != previous_eta else label
                previous_eta = eta
            lines.append(Row(
                f"| {name} | {label} | {f['mean']:.3f} [{f['low']:.3f}, {f['high']:.3f}] "
                f"| ±{f['agents_half']:.3f} | {f['min']:.3f}, {f['max']:.3f} | {f['success']} "
                f"| {f['accepted']} | {f['correct']} |", range(2, 8) if f["made"] else ()))
    return lines


def block_affordances(experiments):
    """The affordance experiment as the paper lays it out: one row per eta, one column
    per condition, the mean over replicates with its 95% interval over replicates."""
    folder, rows, describe = _require(experiments, "affordances", "affordances")
    conditions, table = [], {}
    for f in families(rows, describe, _roots(experiments)):
        if f["label"] not in conditions:
            conditions.append(f["label"])
        table.setdefault(f["eta"], {})[f["label"]] = f
    lines = ["| eta | " + " | ".join(conditions) + " |", "|---" * (len(conditions) + 1) + "|"]
    for eta, cells in table.items():
        lines.append(Row(f"| {eta} | " + " | ".join(
            f"{cells[c]['mean']:.3f} [{cells[c]['low']:.3f}, {cells[c]['high']:.3f}]"
            if c in cells else "—" for c in conditions) + " |",
            [1 + i for i, c in enumerate(conditions) if c in cells and cells[c]["made"]]))
    return lines


def block_recognisers(experiments, name="thresholds", block="recognisers"):
    """The recognisers' accuracy on each replicate's test recordings (from the threshold
    experiment: every condition of a replicate shares its draw of the banks)."""
    folder, rows, describe = _require(experiments, name, block)
    lines = ["| modality | recogniser | test recordings | accuracy: mean over replicates "
             "| min | max | replicates |", "|---|---|---|---|---|---|---|"]
    seen = {}
    roots = _roots(experiments)
    made = {}  # modality -> whether its bank is one that differs per release
    for r in rows:
        for modality, bank in _banks(r["metadata"]).items():
            made.setdefault(modality, _made_bank(_bank_dir(bank, roots)))
    for f in families(rows, describe):
        for key, values in f["accuracy"].items():
            seen.setdefault(key, values)
    if not seen:
        raise BlockError(f"block '{block}': no point of '{name}' records a recogniser's "
                         "accuracy in its metadata.yaml")
    for (modality, recogniser, count), values in seen.items():
        lines.append(Row(f"| {modality} | {recogniser} | {count} | {np.mean(values):.3f} "
                         f"| {min(values):.3f} | {max(values):.3f} | {len(values)} |",
                         (3, 4, 5) if made.get(modality, False) else ()))
    return lines


def read_comparisons(folder):
    path = os.path.join(folder, "comparisons.csv")
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def block_comparisons(experiments, names=PAPER, block="comparisons"):
    lines = ["| experiment | comparison (a − b) | difference: mean [95% CI over replicates] "
             "| 95% CI over agents, half width | a higher in | which is higher |",
             "|---|---|---|---|---|---|"]
    roots = _roots(experiments)
    for name in names:
        folder, rows, describe = _require(experiments, name, block)
        made_conditions = {plot.parse_id(r["point"])[0] for r in rows
                           if depends_on_made_bank(r["metadata"], roots)}
        compared = read_comparisons(folder)
        if not compared:
            raise BlockError(f"block '{block}': {os.path.join(folder, 'comparisons.csv')} "
                             "is missing or empty (the experiment has no `compare:` section?)")
        for c in compared:
            sweep = [k for k in c if k not in (
                "comparison", "a", "b", "replicates", "difference", "replicate_ci95_low",
                "replicate_ci95_high", "agents_ci95_half", "a_better_replicates", "verdict")]
            where = "".join(f", {k.split('.')[-1]} = {c[k]}" for k in sweep)
            verdict = {"a": f"`{c['a']}`", "b": f"`{c['b']}`"}.get(c["verdict"], "neither (0 in the interval)")
            # A comparison with a point that hears the speech bank may move on another
            # release, its verdict (the last cell) too: a difference near 0 can cross it.
            lines.append(Row(
                f"| {name} | `{c['a']}` − `{c['b']}`{where} | {float(c['difference']):.3f} "
                f"[{float(c['replicate_ci95_low']):.3f}, {float(c['replicate_ci95_high']):.3f}] "
                f"| ±{float(c['agents_ci95_half']):.3f} | {c['a_better_replicates']} of "
                f"{c['replicates']} | {verdict} |",
                (2, 3, 4, 5) if {c["a"], c["b"]} & made_conditions else ()))
    return lines


def block_rl_vs_irl(experiments):
    folder, rows, describe = _require(experiments, "rl_vs_irl", "rl_vs_irl")
    lines = ["| point | return, last 100 episodes: mean [95% CI over agents] | success | failure "
             "| steps |", "|---|---|---|---|---|"]
    for f in families(rows, None, _roots(experiments)):
        lines.append(Row(f"| {f['family']} | {f['mean']:.3f} [{f['low']:.3f}, {f['high']:.3f}] "
                         f"| {f['success']} | {f['failure']} | {f['steps']} |",
                         range(1, 5) if f["made"] else ()))
    return lines


def points_block(name):
    """A block of experiment `name`, a row per point: the return over the last episodes
    (mean over agents and its 95% interval), the episode to 90% (best), success, failure."""
    def block(experiments):
        folder, rows, describe = _require(experiments, name, name)
        lines = ["| point | return, last 100 episodes: mean [95% CI over agents] "
                 "| episode to 90% (best) | success | failure |", "|---|---|---|---|---|"]
        roots = _roots(experiments)
        for r in rows:
            mean, low, high = r["return"]
            t90 = "—" if r["t90"] is None else str(r["t90"])
            lines.append(Row(f"| `{r['point']}` | {mean:.3f} [{low:.3f}, {high:.3f}] "
                             f"| {t90} ({r['best']:.3f}) | {_share([r['success']])} "
                             f"| {_share([r['failure']])} |",
                             range(1, 5) if depends_on_made_bank(r["metadata"], roots) else ()))
        return lines
    return block


def block_learners(experiments):
    """experiments/learners.yaml: one row per learner, one column per condition, the
    return over the last 100 episodes with its 95% interval over agents and the success
    rate (mean over replicates when there are several)."""
    folder, rows, describe = _require(experiments, "learners", "learners")
    conditions, learners, table = [], [], {}
    first = {}
    for r in rows:
        first.setdefault(plot.replicate_family(r["point"]), r)
    for f in families(rows, None, _roots(experiments)):
        r = first[f["family"]]
        condition = plot.parse_id(f["family"])[0]
        learner = plot.lookup(r["config"], "learner.plugin")
        if learner is None:
            raise BlockError(f"block 'learners': {os.path.join(folder, r['point'], 'config.yaml')} "
                             "names no learner.plugin")
        if condition not in conditions:
            conditions.append(condition)
        if learner not in learners:
            learners.append(learner)
        table[(learner, condition)] = f
    lines = ["| learner (return, last 100: mean [95% CI over agents], success) | "
             + " | ".join(f"`{c}`" for c in conditions) + " |",
             "|---" * (len(conditions) + 1) + "|"]
    for learner in learners:
        cells, made = [], []
        for i, c in enumerate(conditions):
            f = table.get((learner, c))
            cells.append("—" if f is None else
                         f"{f['mean']:.3f} [{f['low']:.3f}, {f['high']:.3f}], {f['success']}")
            if f is not None and f["made"]:
                made.append(1 + i)
        lines.append(Row(f"| `{learner}` | " + " | ".join(cells) + " |", made))
    return lines


def _made_banks(experiments):
    """[(bank folder as the configs name it, its absolute folder)] of every bank that
    differs per release, in the order the results name them."""
    roots, seen, out = _roots(experiments), set(), []
    for folder, rows, _ in experiments.values():
        for r in rows:
            for manifest in _banks(r["metadata"]).values():
                d = _bank_dir(manifest, roots)
                if d is not None and d not in seen and _made_bank(d):
                    seen.add(d)
                    shown = os.path.relpath(d)
                    out.append((d if shown.startswith("..") else shown, d))
    return out


def block_provenance(experiments):
    """Where the tables were made: the system and the versions of the tools that made
    each bank that differs per release (its provenance.yaml, from tools/make_speech_bank)."""
    where = {}  # how a bank was made -> the banks made so, in the order the results name them
    for name, folder in _made_banks(experiments):
        made = plot.read_yaml(os.path.join(folder, "provenance.yaml"))
        if not made:
            how = ("by tools it does not record (no provenance.yaml: an older "
                   "tools/make_speech_bank made it)")
        else:
            tools = [f"{k} {v}" for k, v in made.items() if k != "system"]
            how = (f"on {made.get('system', 'an unrecorded system')} by "
                   + (", ".join(tools[:-1]) + " and " + tools[-1] if len(tools) > 1 else "".join(tools)))
        where.setdefault(how, []).append(f"`{name}`")
    if not where:
        return ["Made from banks that are the same on every release."]
    parts = [(" and ".join(names) if len(names) < 3 else ", ".join(names[:-1]) + " and " + names[-1])
             + " " + how for how, names in where.items()]
    banks = sum(len(names) for names in where.values())
    return [f"Made with the speech bank{'s' if banks > 1 else ''} " + "; ".join(parts) + ". On another release (or other "
            "versions of these tools) the speech bank differs a little, and `--check-readme` "
            "compares exactly what does not hear it (the RL and gesture rows); the rows that hear "
            "it may move, a comparison's verdict too, and are counted (docs/statistics.md, "
            "\"Where the tables hold\")."]


def block_claims(experiments):
    """Where the paper's findings hold, from the two maps of experiments/claims_map.yaml
    (tools/claims_map.py): per finding, the cells where it holds, is reversed and is
    undecided, and where it holds; then where the measured recognisers lie."""
    import claims_map
    lines = []
    for name in ("claims_accuracy", "claims_calibration"):
        folder, rows, describe = _require(experiments, name, "claims")
        if not claims_map.is_map(folder):
            raise BlockError(f"block 'claims': {folder} is not swept over two axes with comparisons")
        lines += claims_map.holds_table(folder, name) + [""]
    points = claims_map.measured_points(experiments)
    roots = _roots(experiments)
    # Measured on the speech bank, which differs a little from one release to the next.
    made = any(depends_on_made_bank(r["metadata"], roots)
               for _, rows, _ in experiments.values() for r in rows)
    lines.append(Row("The measured recognisers (mean accuracy over the points of each experiment): "
                     + ("; ".join(f"{', '.join(labels)}: speech {s:.3f}, gestures {g:.3f}"
                                  for (s, g), labels in claims_map.measured_places(points))
                        or "none in these results") + ".",
                     (0,) if made else ()))
    return lines


BLOCKS = {"provenance": block_provenance, "claims": block_claims, "paper": block_paper, "affordances": block_affordances,
          "recognisers": block_recognisers,
          "comparisons": block_comparisons, "rl_vs_irl": block_rl_vs_irl,
          "protocol": lambda e: block_paper(e, PROTOCOL, "protocol"),
          "protocol_recognisers": lambda e: block_recognisers(e, PROTOCOL[0], "protocol_recognisers"),
          "protocol_comparisons": lambda e: block_comparisons(e, PROTOCOL, "protocol_comparisons"),
          "trainers": points_block("trainers"), "agent_trainer": points_block("agent_trainer"),
          "learners": block_learners}


def has_blocks(text):
    """Whether `text` holds at least one `<!-- report:NAME -->` block."""
    return BLOCK.search(text) is not None


def committed_provenance(text):
    """The text of `text`'s provenance block as it stands (None if it has none)."""
    for m in BLOCK.finditer(text):
        if m.group(2) == "provenance":
            return m.group(3)
    return None


def rewrite(text, experiments, path, produced=None):
    """`text` with every block replaced by what `experiments` give; BlockError names the
    file and line of a block that is unknown or cannot be filled. `produced`, a dict,
    receives each block's rows by name."""
    def fill(match):
        name = match.group(2)
        line = text.count("\n", 0, match.start()) + 1
        if name not in BLOCKS:
            raise BlockError(f"{path}:{line}: unknown block 'report:{name}'; known: "
                             + ", ".join(BLOCKS))
        try:
            body = BLOCKS[name](experiments)
        except BlockError as e:
            raise BlockError(f"{path}:{line}: {e}")
        if produced is not None:
            produced[name] = (line, body)
        return match.group(1) + "\n".join(body) + "\n" + match.group(4)
    new = BLOCK.sub(fill, text)
    if new == text and not BLOCK.search(text):
        raise BlockError(f"{path}: no '<!-- report:NAME -->' blocks")
    return new


def diff(old, new, path):
    return "".join(difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                        f"{path} (committed)", f"{path} (from the results)"))


def _cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def check(text, experiments, path, provenance=None):
    """Compares `text`'s blocks with what `experiments` give: (ok, report lines). Where
    the provenance block agrees (the same system and bank tools), every digit must be
    the same. Elsewhere the cells that depend on a per-release bank (Row.made) may
    differ and are counted (a comparison's verdict among them: its moves are listed); every
    other cell must be the same, and a difference there fails the check. The provenance block is `text`'s own,
    or else `provenance`, the committed provenance block of another file checked with it
    (committed_provenance()); with neither, every digit must be the same."""
    produced = {}
    new = rewrite(text, experiments, path, produced)
    if new == text:
        return True, [f"report: {path}: its result blocks match the results"]
    old_blocks = {m.group(2): m.group(3) for m in BLOCK.finditer(text)}
    committed = old_blocks.get("provenance", provenance)
    here = produced["provenance"][1] if "provenance" in produced else block_provenance(experiments)
    if committed is None or committed == "\n".join(here) + "\n":
        return False, [diff(text, new, path),
                       f"report: {path}: its result blocks differ from the results (above)"]
    out = [f"report: {path}: its tables were made elsewhere:",
           "  README:  " + committed.strip(),
           "  here:    " + here[0]]
    compared = moved = 0
    failures, verdicts = [], []
    for name, (line, rows) in produced.items():
        if name == "provenance":
            continue
        old = old_blocks[name].rstrip("\n").split("\n") if old_blocks[name].strip() else []
        if len(old) != len(rows):
            failures.append(f"{path}:{line}: block '{name}' has {len(old)} lines; the results "
                            f"give {len(rows)}")
            continue
        for i, (o, n) in enumerate(zip(old, rows)):
            made = getattr(n, "made", frozenset())
            oc, nc = _cells(o), _cells(n)
            if len(oc) != len(nc) or any(oc[k] != nc[k] for k in range(len(nc)) if k not in made):
                failures.append(f"{path}:{line + 1 + i}: block '{name}': a cell that does not "
                                f"depend on the speech bank differs:\n    README:  {o}\n    results: {n}")
                continue
            compared += len(nc) - len(made)
            if o != n:
                moved += 1
                if name == "comparisons" and oc[-1] != nc[-1]:
                    verdicts.append(f"  {path}:{line + 1 + i}: the verdict of {oc[1]} moved: "
                                    f"{oc[-1]} -> {nc[-1]} ({oc[2]} -> {nc[2]})")
    out.append(f"  {compared} cells that do not depend on the speech bank "
               f"compared: {'all the same' if not failures else f'{len(failures)} rows differ'}; "
               f"{moved} of the rows that hear the speech bank moved, as a bank made by other tool "
               f"versions does, {len(verdicts)} verdicts among them (docs/statistics.md)")
    return not failures, failures + out + verdicts
