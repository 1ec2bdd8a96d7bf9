#!/usr/bin/env python3
"""Draws `ves report`'s figure for a sweep with an axis of names (e.g. block
kinds) against an axis of numbers, from the table.csv it wrote into DIR.

    categories.py DIR NUMBERLABEL NAMELABEL TIMELABEL [measure]

Writes lines.png: left, mean time to completion against the numbers, one line
per name, with 95 % confidence intervals (Student's t over completed runs);
right, the share of runs that completed, with 95 % Wilson intervals. With
"measure", TIMELABEL names a measure: its mean over the runs that have a value,
and the share of runs with one.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from scipy.stats import t as student  # noqa: E402


def ci95(sd, n):
    return student.ppf(0.975, n - 1) * sd / math.sqrt(n) if n > 1 else 0.0


def wilson(k, n, z=1.959964):
    if n == 0:
        return 0.0, 0.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return centre - half, centre + half


def main():
    out, xlabel, namelabel, tlabel = sys.argv[1:5]
    measure = len(sys.argv) > 5 and sys.argv[5] == "measure"
    with open(os.path.join(out, "table.csv"), newline="") as f:
        rows = list(csv.reader(f))[1:]
    names = []
    for r in rows:
        if r[0] not in names:
            names.append(r[0])
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.5))
    colours = plt.get_cmap("tab10")
    for i, name in enumerate(names):
        mine = sorted((float(r[1]), int(r[2]), int(r[3]), r[5], r[6]) for r in rows if r[0] == name)
        done = [m for m in mine if m[3]]
        colour = colours(i % 10)
        left.errorbar([m[0] for m in done], [float(m[3]) for m in done],
                      yerr=[ci95(float(m[4] or 0), m[2]) for m in done], fmt="o-", ms=4, capsize=3, lw=1.2,
                      color=colour, label=name)
        share = [m[2] / m[1] for m in mine]
        lo_hi = [wilson(m[2], m[1]) for m in mine]
        right.errorbar([m[0] for m in mine], share,
                       # max(0, ...): at a share of 0 or 1 rounding can put Wilson's bound a hair inside it
                       yerr=[[max(0.0, s - lh[0]) for s, lh in zip(share, lo_hi)], [max(0.0, lh[1] - s) for s, lh in zip(share, lo_hi)]],
                       fmt="o-", ms=4, capsize=3, lw=1.2, color=colour, label=name)
    if not measure:
        left.set_ylim(bottom=0)  # a mean of two runs can have an interval reaching below 0
    left.set_xlabel(xlabel)
    left.set_ylabel(tlabel)
    left.set_title(f"Mean {tlabel.split(' (')[0]} (runs with a value; bars: 95 % CI)" if measure
                   else "Mean time to completion (completed runs; bars: 95 % CI)")
    left.grid(alpha=0.3)
    left.legend(title=namelabel, fontsize="small", title_fontsize="small")
    right.set_xlabel(xlabel)
    right.set_ylabel("runs with a value (share)" if measure else "runs completed (share)")
    right.set_ylim(-0.03, 1.03)
    right.set_title(("Runs with a value" if measure else "Completion") + " (bars: 95 % Wilson interval)")
    right.grid(alpha=0.3)
    right.legend(title=namelabel, fontsize="small", title_fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "lines.png"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
