#!/usr/bin/python3
"""Reliability plot of a recogniser: accuracy per confidence bin (reliability.csv of
`irl recognizer eval`), with the number of predictions per bin.

  tools/plot_reliability.py results/recognizers/speech/reliability.csv [--out F] [--title T]
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table")
    ap.add_argument("--out")
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    try:
        with open(args.table, newline="") as f:
            rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    except (OSError, ValueError, KeyError) as e:
        print(f"plot_reliability.py: error: {args.table}: {e}", file=sys.stderr)
        sys.exit(2)
    centres = [(r["bin_low"] + r["bin_high"]) / 2 for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.bar(centres, [r["accuracy"] for r in rows], width=0.09, color="tab:blue", alpha=0.7, label="accuracy")
    ax.plot([0, 1], [0, 1], "k--", linewidth=1, label="perfectly calibrated")
    for c, r in zip(centres, rows):
        if r["count"]:
            ax.text(c, min(r["accuracy"], 0.95) + 0.02, f"{int(r['count'])}", ha="center", fontsize=7)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("confidence")
    ax.set_ylabel("accuracy (count above the bar)")
    ax.set_title(args.title)
    ax.legend(loc="upper left", fontsize=8)
    fig.tight_layout()
    out = args.out or os.path.join(os.path.dirname(args.table), "reliability.png")
    fig.savefig(out, dpi=110)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
