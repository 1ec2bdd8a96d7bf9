#!/usr/bin/env python3
"""Draws the figure of `ves report A B` from the comparison.csv it wrote.

Only drawing happens here: means, differences and confidence intervals were
computed by `ves report`. Usage:
    compare_plots.py DIR XLABEL YLABEL NAME_A NAME_B TIMELABEL
Writes difference.png: left, B - A over both axes (a diverging map, white at
no difference); right, mean frames of A and B against the first axis at the
second axis's first value (the column a change usually shows up in), with
95 % confidence intervals.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402


def number(text):
    return float(text) if text else None


def main():
    out, xlabel, ylabel, name_a, name_b, tlabel = sys.argv[1:7]
    with open(os.path.join(out, "comparison.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    xkey, ykey = list(rows[0].keys())[:2] if rows else ("x", "y")
    for r in rows:
        r["x"], r["y"] = r[xkey], r[ykey]
    xs = sorted({float(r["x"]) for r in rows})
    ys = sorted({float(r["y"]) for r in rows})
    diff = {(float(r["x"]), float(r["y"])): number(r["difference"]) for r in rows}

    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    known = [v for v in diff.values() if v is not None]
    span = max([abs(v) for v in known] + [1.0])
    norm = TwoSlopeNorm(vmin=-span, vcenter=0.0, vmax=span)
    if len(xs) >= 2 and len(ys) >= 2:
        grid = [[diff.get((x, y)) if diff.get((x, y)) is not None else math.nan for x in xs] for y in ys]
        mesh = left.pcolormesh(xs, ys, grid, cmap="RdBu_r", norm=norm, shading="nearest")
    else:
        mesh = left.scatter([k[0] for k in diff], [k[1] for k in diff],
                            c=[v if v is not None else math.nan for v in diff.values()], cmap="RdBu_r", norm=norm, s=120)
    fig.colorbar(mesh, ax=left, label=f"{name_b} − {name_a}: difference of mean frames")
    left.set_xlabel(xlabel)
    left.set_ylabel(ylabel or "(none)")
    left.set_title(f"{name_b} minus {name_a}")

    first = ys[0]
    for name, mean, sd, n, colour in ((name_a, "mean_a", "sd_a", "completed_a", "tab:blue"),
                                      (name_b, "mean_b", "sd_b", "completed_b", "tab:red")):
        pts = [(float(r["x"]), float(r[mean]), float(r[sd] or 0), int(r[n]))
               for r in rows if float(r["y"]) == first and r[mean]]
        pts.sort()
        err = [1.96 * s / math.sqrt(k) if k > 1 else 0 for _, _, s, k in pts]
        right.errorbar([p[0] for p in pts], [p[1] for p in pts], yerr=err, fmt="o-", ms=4, capsize=3,
                       color=colour, label=name)
    right.set_xlabel(xlabel)
    right.set_ylabel(tlabel)
    right.set_title(f"at {ylabel} = {first:g} (bars: 95 % CI of the mean)" if ylabel else "mean frames")
    right.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "difference.png"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
