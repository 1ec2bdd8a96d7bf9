#!/usr/bin/env python3
"""Draws the figures of `ves report` from the CSVs it wrote into DIR.

Only drawing happens here: every number (means, standard deviations, fitted
A, T1, K, R^2) was computed by `ves report` from SQL. Usage:
    plots.py DIR XLABEL YLABEL
Writes contour.png (thesis Figure 17), side-views.png (Figure 18) and
fits.png (Figure 19).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def side_view(ax, along, lines, value, along_label, line_label):
    """Mean frames against one axis, one line per value of the other."""
    cmap = plt.get_cmap("viridis")
    for i, line in enumerate(lines):
        pts = [(a, value(a, line)) for a in along if value(a, line) is not None]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=3, color=cmap(i / max(1, len(lines) - 1)),
                label=f"{line:g}")
    ax.set_xlabel(along_label)
    ax.set_ylabel("mean frames")
    ax.set_title(f"against {along_label}, one line per {line_label}")
    if len(lines) <= 12:
        ax.legend(fontsize="small")


def main():
    out, xlabel, ylabel = sys.argv[1], sys.argv[2], sys.argv[3] or "(none)"
    cells = [r for r in read(os.path.join(out, "table.csv")) if r["mean_frames"]]
    fits = read(os.path.join(out, "fits.csv"))
    xs = sorted({float(r["x"]) for r in cells})
    ys = sorted({float(r["y"]) for r in cells})
    mean = {(float(r["x"]), float(r["y"])): float(r["mean_frames"]) for r in cells}

    # Figure 17: frames over agents x range.
    fig, ax = plt.subplots(figsize=(7, 5))
    if len(xs) >= 2 and len(ys) >= 2:
        grid = [[mean.get((x, y), math.nan) for x in xs] for y in ys]
        # Levels spaced by ratio: frames fall steeply then level off, and even
        # steps would spend every level on the steep part.
        values = [v for v in mean.values() if v > 0]
        lo, hi = min(values), max(values)
        levels = [lo * (hi / lo) ** (k / 14) for k in range(15)] if hi > lo else 14
        cs = ax.contourf(xs, ys, grid, levels=levels, cmap="viridis")
        ax.contour(xs, ys, grid, levels=levels, colors="k", linewidths=0.4)
        fig.colorbar(cs, ax=ax, label="mean frames to completion")
    else:
        sc = ax.scatter([c[0] for c in mean], [c[1] for c in mean], c=list(mean.values()), cmap="viridis", s=80)
        fig.colorbar(sc, ax=ax, label="mean frames to completion")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title("Frames to completion")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "contour.png"), dpi=100)
    plt.close(fig)

    # Figure 18: the two side views.
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5))
    side_view(left, xs, ys, lambda along, line: mean.get((along, line)), xlabel, ylabel)
    side_view(right, ys, xs, lambda along, line: mean.get((line, along)), ylabel, xlabel)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "side-views.png"), dpi=100)
    plt.close(fig)

    # Figure 19: data and fitted T(N) = A + T1 exp(-K N) per range.
    cmap = plt.get_cmap("viridis")
    fig, ax = plt.subplots(figsize=(7, 5))
    shown = fits if len(fits) <= 8 else fits[:: max(1, len(fits) // 8)]
    for i, f in enumerate(shown):
        y = float(f["y"])
        a, t1, k = float(f["A"]), float(f["T1"]), float(f["K"])
        color = cmap(i / max(1, len(shown) - 1))
        pts = [(x, mean[(x, y)]) for x in xs if (x, y) in mean]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", ms=4, color=color)
        lo, hi = min(xs), max(xs)
        grid = [lo + (hi - lo) * j / 200 for j in range(201)]
        ax.plot(grid, [a + t1 * math.exp(-k * n) for n in grid], "-", color=color,
                label=f"{y:g}: A={a:.0f} T1={t1:.0f} K={k:.3f} R²={float(f['R2']):.3f}")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("mean frames")
    ax.set_title("T(N) = A + T1·exp(−K·N)")
    if shown:
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fits.png"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
