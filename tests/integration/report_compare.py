#!/usr/bin/env python3
"""ves report A B against two databases written by hand: per shared point both
means, B - A and its 95 % confidence interval (Welch; with equal sizes and
standard deviations the degrees of freedom are 2n - 2, and the half-width is
Student's t from the table times the standard error), the Markdown table marks
the differences whose interval excludes 0, the figure is drawn, and sweeps
over other axes or a missing database are refused in one line."""
import csv
import math
import os
import sqlite3
import tempfile

from common import Checks, args, png_pixels, run

a = args()
checks = Checks("report_compare")
tmp = tempfile.mkdtemp(prefix="ves-compare-")
T975_8 = 2.306004  # Student's t, 97.5 %, 8 degrees of freedom


def database(name, axes, cells):
    """cells: {(x, y): [frames...]}; None frames = a run that did not complete."""
    path = os.path.join(tmp, name + ".sqlite")
    c = sqlite3.connect(path)
    c.execute("CREATE TABLE sweeps(id TEXT PRIMARY KEY, name TEXT NOT NULL, scenario TEXT NOT NULL, runs INTEGER NOT NULL,"
              " repetitions INTEGER NOT NULL, base_seed INTEGER NOT NULL, axes TEXT NOT NULL, document TEXT NOT NULL,"
              " submitted TEXT NOT NULL)")
    cols = ", ".join(f'"{x}"' for x in axes)
    c.execute('CREATE TABLE runs(sweep_id TEXT NOT NULL, run INTEGER NOT NULL, repetition INTEGER NOT NULL, seed INTEGER NOT NULL,'
              ' frames INTEGER, completed INTEGER NOT NULL, reason TEXT, blocks_placed INTEGER, blocks_total INTEGER,'
              ' stuck_agents INTEGER, failure TEXT, attempts INTEGER NOT NULL, wall_seconds REAL, unit TEXT, host TEXT,'
              f' finished_at TEXT, {cols}, PRIMARY KEY(sweep_id, run))')
    c.execute("INSERT INTO sweeps VALUES(?, ?, 'thesis-testcase', 0, 5, 1, ?, '', '2026-01-01')", (name + "-id", name, ",".join(axes)))
    n = 0
    for (x, y), frames in cells.items():
        for rep, f in enumerate(frames):
            done = f is not None
            values = (name + "-id", n, rep, n, f if done else 200000, 1 if done else 0, None if done else "frame limit",
                      24, 24, 0, None, 1, 0.1, "u", "h", "t", x, y)[:16 + len(axes)]
            c.execute(f"INSERT INTO runs VALUES({','.join('?' * len(values))})", values)
            n += 1
    c.commit()
    c.close()
    return path


axes = ["agents.count", "agents.sensor[block].range"]
base = [-20, -10, 0, 10, 20]  # mean 0, sample sd sqrt(250)
A = {(1, 10): [30000 + d for d in base], (1, 20): [20000 + d for d in base],
     (2, 10): [15000 + d for d in base], (2, 20): [12000 + d for d in base], (3, 10): [9000 + d for d in base]}
B = {(1, 10): [30005 + d for d in base], (1, 20): [20000 + d for d in base],
     (2, 10): [11000 + d for d in base], (2, 20): [12000 + d for d in base] + [None], (4, 10): [7000]}
da, db = database("alpha", axes, A), database("beta", axes, B)
out = os.path.join(tmp, "out")
r = run(a.ves, "report", da, db, "--out", out)
checks.check(r.returncode == 0 and "4 shared points" in r.stdout, f"report A B runs: {r.returncode} {r.stdout} {r.stderr}")
rows = {(int(float(x["agents.count"])), int(float(x["agents.sensor[block].range"]))): x
        for x in csv.DictReader(open(os.path.join(out, "comparison.csv")))}
checks.check(sorted(rows) == [(1, 10), (1, 20), (2, 10), (2, 20)], f"only shared points: {sorted(rows)}")
half = T975_8 * math.sqrt(250 / 5 + 250 / 5)
for key, diff in (((1, 10), 5), ((1, 20), 0), ((2, 10), -4000), ((2, 20), 0)):
    row = rows.get(key, {})
    checks.check(abs(float(row.get("difference", "nan")) - diff) < 1e-6, f"{key}: B - A = {diff}: {row}")
    checks.check(abs(float(row.get("ci95", "nan")) - half) / half < 0.005, f"{key}: 95 % CI ±{half:.3f}: {row.get('ci95')}")
checks.check(rows[(2, 20)]["runs_b"] == "6" and rows[(2, 20)]["completed_b"] == "5", "an incomplete run is counted, not averaged")
md = open(os.path.join(out, "comparison.md")).read()
checks.check("**-4000 ±" in md and "+5 ±" in md and "**+5" not in md and "[5/6]" in md,
             f"the table marks the sure difference, not the unsure one, and shows incomplete runs: {md}")
png = os.path.join(out, "difference.png")
w, h, px = png_pixels(open(png, "rb").read()) if os.path.exists(png) else (0, 0, [])
colours = {bytes(row[i:i + 4]) for row in px[::10] for i in range(0, len(row), 4 * 13)}
checks.check(w >= 800 and len(colours) > 20, f"difference.png drawn ({w}x{h}, {len(colours)} colours)")
checks.check(sorted(os.listdir(out)) == ["comparison.csv", "comparison.md", "difference.png"], f"nothing else left: {os.listdir(out)}")

other = database("gamma", ["agents.count"], {(1, 0): [5]})
r = run(a.ves, "report", da, other, "--out", os.path.join(tmp, "o2"))
lines = r.stderr.strip().splitlines()
checks.check(r.returncode == 2 and len(lines) == 1 and "only sweeps over the same axes compare" in lines[0],
             f"different axes are refused in one line: {lines}")
r = run(a.ves, "report", da, os.path.join(tmp, "missing.sqlite"), "--out", os.path.join(tmp, "o3"))
checks.check(r.returncode == 2 and "missing.sqlite: no such database" in r.stderr and not os.path.exists(os.path.join(tmp, "o3")),
             f"a missing B is refused and nothing is made: {r.stderr}")
r = run(a.ves, "report", da, "--sweep-b", "x")
checks.check(r.returncode == 2 and "needs two databases" in r.stderr, f"--sweep-b alone is refused: {r.stderr}")
checks.done()
