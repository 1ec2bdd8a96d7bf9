#!/usr/bin/env python3
"""Fits the thesis's model T(N) = A + T1 * exp(-K * N) (Figure 19) to the
cell means `ves report` wrote into DIR/table.csv, one fit per value of the
second axis, with scipy's curve_fit. Usage:
    fits.py DIR
Writes DIR/fits.csv: the second axis's value, A, T1, K, R^2 (1 - SSE/SST of
the cell means), the number of points, the standard errors of A, T1 and K
(from the covariance of the fit, scaled by the residuals), and a note when
there are fewer than FEW_POINTS points (three a parameter). The fit is
unweighted, as the thesis fitted its means: weighting each mean by its
standard error lets the many tight points of the plateau decide the curve,
and the model, which has no term for the plateau's slow drift, then misses
the steep part (R^2 0.75-0.97 instead of 0.98-0.99 on the full sweep). A series needs 3 or more distinct values
of the first axis; when none has, there is nothing to fit: a warning says so
and no fits.csv is written.
"""
import csv
import math
import os
import sys

import numpy as np
from scipy.optimize import curve_fit


def model(n, a, t1, k):
    return a + t1 * np.exp(-k * n)


def start(n, t):
    """A, T1 and K to start from: K on a coarse grid, A and T1 exact for each."""
    best = None
    for k in np.concatenate([np.linspace(0.005, 0.1, 20), np.linspace(0.1, 5, 99)]):
        design = np.column_stack([np.ones_like(n), np.exp(-k * n)])
        coef, *_ = np.linalg.lstsq(design, t, rcond=None)
        sse = float(np.sum((design @ coef - t) ** 2))
        if best is None or sse < best[0]:
            best = (sse, coef[0], coef[1], k)
    return best[1:]


def fit(n, t):
    n, t = np.asarray(n, float), np.asarray(t, float)
    p0 = start(n, t)
    try:
        p, cov = curve_fit(model, n, t, p0=p0, maxfev=20000)
    except (RuntimeError, ValueError):
        p, cov = np.asarray(p0), np.full((3, 3), np.inf)
    resid = t - model(n, *p)
    sst = float(np.sum((t - t.mean()) ** 2))
    r2 = 1 - float(np.sum(resid ** 2)) / sst if sst > 0 else 1.0
    errs = [math.sqrt(v) if np.isfinite(v) and v >= 0 else math.inf for v in np.diag(cov)]
    return p, errs, r2


# Three parameters need about three points each before R^2 says anything:
# with fewer, a curve through every point gives R^2 = 1.000 and means nothing.
FEW_POINTS = 9


def main():
    out = sys.argv[1]
    with open(os.path.join(out, "table.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if r[4]]
    xname, yname = header[0], header[1]
    series = {}
    for r in rows:
        series.setdefault(float(r[1]), []).append((float(r[0]), float(r[4])))
    lines = []
    for y in sorted(series):
        pts = sorted(series[y])
        if len({p[0] for p in pts}) < 3:
            continue
        (a, t1, k), (ea, et1, ek), r2 = fit([p[0] for p in pts], [p[1] for p in pts])
        note = f"only {len(pts)} points for 3 parameters: R² means little" if len(pts) < FEW_POINTS else ""
        lines.append([f"{y:.12g}", f"{a:.10g}", f"{t1:.10g}", f"{k:.10g}", f"{r2:.10g}", str(len(pts)),
                      f"{ea:.6g}", f"{et1:.6g}", f"{ek:.6g}", note])
    if not lines:
        print(f"ves report: warning: no fit of T(N) = A + T1*exp(-K*N): it needs 3 or more values of {xname}"
              f" per {yname if yname != '(none)' else 'series'}; fits.csv is not written", file=sys.stderr)
        return
    with open(os.path.join(out, "fits.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow([yname, "A", "T1", "K", "R2", "points", "A_se", "T1_se", "K_se", "note"])
        w.writerows(lines)


if __name__ == "__main__":
    main()
