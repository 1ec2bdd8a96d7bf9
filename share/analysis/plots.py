#!/usr/bin/env python3
"""Draws the figures of `ves report` from the CSVs it wrote into DIR.

Only drawing happens here: the cell means and standard deviations come from
SQL (`ves report`), the fits from fits.py. Usage:
    plots.py DIR XLABEL YLABEL TIMELABEL [FORMAT]
Writes contour.FORMAT (thesis Figure 17; a heat map of the cells with their
values when an axis has fewer than COARSE values, where a contour would be
drawn between too few points), side-views.FORMAT (Figure 18) and, when
fits.csv exists, fits.FORMAT (Figure 19). FORMAT is png (default), svg or pdf.
Error bars are 95 % confidence intervals of the mean (Student's t over the
completed runs). Lines take the darker 85 % of viridis: its yellow end does
not show on white.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.fonttype"] = "none"  # words stay words in an SVG: a paper's editor can change them
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402
from scipy.stats import t as student  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, list(reader)


def ci95(sd, n):
    return student.ppf(0.975, n - 1) * sd / math.sqrt(n) if n > 1 else 0.0


COARSE = 8  # fewer values than this on an axis: a heat map, not a contour


def decimals_for(values):
    """Decimal places that show how values differ: one significant digit of their
    spread (of their size when all are equal), 0 to 6 (as ves report's tables)."""
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return 0
    scale = (max(finite) - min(finite)) or max(abs(v) for v in finite)
    return 0 if scale == 0 else min(6, max(0, 1 - math.floor(math.log10(scale))))


def number_format(values):
    """25,000 for frames, 0.23 for a measure between 0 and 1."""
    places = decimals_for(values)
    return lambda v, _=None: f"{v:,.{places}f}"


THOUSANDS = FuncFormatter(lambda v, _: f"{v:,.0f}")  # frames as 25,000, not 25000


def line_colour(i, n):
    """The i-th of n lines, from viridis without its pale yellow end."""
    return plt.get_cmap("viridis")(0.85 * i / max(1, n - 1))


def round_levels(lo, hi, count=14):
    """Contour levels at round numbers (1, 1.5, 2, 3, 4, 5, 6, 8 x 10^k), about
    evenly spaced by ratio: frames fall steeply, then level off."""
    if not hi > lo > 0:
        return None
    nice = sorted({m * 10 ** e for e in range(int(math.floor(math.log10(lo))) - 1, int(math.log10(hi)) + 2)
                   for m in (1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8)})
    inside = [v for v in nice if lo <= v <= hi]
    below = [v for v in nice if v < lo][-1:]
    above = [v for v in nice if v > hi][:1]
    levels = below + inside + above
    step = max(1, round(len(levels) / count))
    kept = levels[::step]
    if kept[-1] < hi:
        kept.append(above[0] if above else hi)
    return kept


def side_view(ax, along, lines, cell, along_label, line_label, time_label):
    """Mean frames against one axis, one line per value of the other, with 95 % CIs."""
    shown = lines if len(lines) <= 12 else lines[:: max(1, len(lines) // 10)]
    plotted = []
    for i, line in enumerate(shown):
        pts = [(a, cell(a, line)) for a in along if cell(a, line)]
        plotted += [p[1][0] for p in pts]
        ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[ci95(p[1][1], p[1][2]) for p in pts],
                    fmt="o-", ms=3, capsize=2, lw=1, color=line_colour(i, len(shown)), label=f"{line:g}")
    ax.set_xlabel(along_label)
    ax.set_ylabel(time_label)
    ax.yaxis.set_major_formatter(FuncFormatter(number_format(plotted)))
    ax.set_title(f"one line per {line_label}" + ("" if len(shown) == len(lines) else " (every few shown)"))
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small", title=line_label, title_fontsize="small")


def main():
    out, xlabel, ylabel, tlabel = sys.argv[1], sys.argv[2], sys.argv[3] or "(none)", sys.argv[4]
    fmt = sys.argv[5] if len(sys.argv) > 5 else "png"
    _, rows = read(os.path.join(out, "table.csv"))
    cells = {(float(r[0]), float(r[1])): (float(r[4]), float(r[5] or 0), int(r[3])) for r in rows if r[4]}
    xs = sorted({k[0] for k in cells})
    ys = sorted({k[1] for k in cells})
    mean = {k: v[0] for k, v in cells.items()}

    # Figure 17: frames over both axes.
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    values = [v for v in mean.values() if v > 0]
    levels = round_levels(min(values), max(values)) if values else None
    if len(xs) >= 2 and len(ys) >= 2 and (len(xs) < COARSE or len(ys) < COARSE):
        # A coarse grid: each cell as it was measured, with its value written in.
        grid = [[mean.get((x, y), math.nan) for x in xs] for y in ys]
        im = ax.imshow(grid, origin="lower", cmap="viridis", aspect="auto")
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
        top = max(values) if values else 1
        shown_as = number_format(list(mean.values()))
        for j, y in enumerate(ys):
            for i, x in enumerate(xs):
                v = mean.get((x, y))
                if v is not None:
                    ax.text(i, j, shown_as(v), ha="center", va="center", fontsize=8,
                            color="white" if v < 0.6 * top else "black")
        fig.colorbar(im, ax=ax, label=tlabel, format=FuncFormatter(number_format(list(mean.values()))))
    elif len(xs) >= 2 and len(ys) >= 2 and levels:
        grid = [[mean.get((x, y), math.nan) for x in xs] for y in ys]
        cs = ax.contourf(xs, ys, grid, levels=levels, cmap="viridis")
        lines = ax.contour(xs, ys, grid, levels=levels, colors="k", linewidths=0.4)
        level_text = number_format(levels)
        ax.clabel(lines, fmt=level_text, fontsize=7)  # levels are round, not evenly spaced: each is labelled
        bar = fig.colorbar(cs, ax=ax, label=tlabel, ticks=levels)
        bar.ax.set_yticklabels([level_text(v) for v in levels])
    else:
        sc = ax.scatter([c[0] for c in mean], [c[1] for c in mean], c=list(mean.values()), cmap="viridis", s=80)
        fig.colorbar(sc, ax=ax, label=tlabel)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title("Mean time to completion" if "frames" in tlabel.split(" (")[-1] or not tlabel else f"Mean {tlabel}")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"contour.{fmt}"), dpi=100)
    plt.close(fig)

    # Figure 18: the two side views (one, for a sweep of one axis).
    if len(ys) > 1:
        fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.5))
        side_view(right, ys, xs, lambda along, line: cells.get((line, along)), ylabel, xlabel, tlabel)
    else:
        fig, left = plt.subplots(figsize=(7.5, 5.5))
    side_view(left, xs, ys, lambda along, line: cells.get((along, line)), xlabel, ylabel, tlabel)
    if len(ys) == 1:
        left.set_title(f"{tlabel} against {xlabel}")
        if left.get_legend():
            left.get_legend().remove()
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"side-views.{fmt}"), dpi=100)
    plt.close(fig)

    # Figure 19: data and fitted T(N) = A + T1 exp(-K N) per value of the second axis.
    fits_path = os.path.join(out, "fits.csv")
    if not os.path.exists(fits_path):
        return
    header, fits = read(fits_path)
    fig, ax = plt.subplots(figsize=(8, 5.5))
    noted = header.index("note") if "note" in header else None
    shown = fits if len(fits) <= 8 else fits[:: max(1, len(fits) // 8)]
    for i, f in enumerate(shown):
        y = float(f[0])
        a, t1, k, r2 = float(f[1]), float(f[2]), float(f[3]), float(f[4])
        ea, et1, ek = float(f[6]), float(f[7]), float(f[8])
        color = line_colour(i, len(shown))
        note = f[noted] if noted is not None and noted < len(f) else ""
        pts = [(x, cells[(x, y)]) for x in xs if (x, y) in cells]
        ax.errorbar([p[0] for p in pts], [p[1][0] for p in pts], yerr=[ci95(p[1][1], p[1][2]) for p in pts],
                    fmt="o", ms=4, capsize=2, color=color)
        lo, hi = min(xs), max(xs)
        grid = [lo + (hi - lo) * j / 200 for j in range(201)]
        ax.plot(grid, [a + t1 * math.exp(-k * n) for n in grid], "-", color=color,
                label=f"{y:g}: A={a:,.0f}±{ea:,.0f}  T1={t1:,.0f}±{et1:,.0f}  K={k:.3f}±{ek:.3f}  " +
                (f"({note})" if note else f"R²={r2:.3f}"))
    ax.set_xlabel(xlabel)
    ax.set_ylabel(tlabel)
    ax.yaxis.set_major_formatter(THOUSANDS)
    ax.set_title("T(N) = A + T1·exp(−K·N), ± one standard error; bars: 95 % CI")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="x-small", title=ylabel, title_fontsize="x-small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"fits.{fmt}"), dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    main()
