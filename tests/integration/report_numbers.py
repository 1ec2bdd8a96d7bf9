#!/usr/bin/env python3
"""ves report against a database written by hand (the schema of
servers/results/README.md): means and standard deviations equal a hand
computation, incomplete runs are counted but not averaged, and the exponential
fit recovers a known curve."""
import csv
import math
import os
import subprocess
import sqlite3
import statistics
import tempfile

from common import Checks, args, run

a = args()
checks = Checks("report_numbers")


def hand_database(path):
    """A results database with the schema servers/results writes, empty."""
    c = sqlite3.connect(path)
    c.execute("CREATE TABLE sweeps(id TEXT PRIMARY KEY, name TEXT NOT NULL, scenario TEXT NOT NULL, runs INTEGER NOT NULL,"
              " repetitions INTEGER NOT NULL, base_seed INTEGER NOT NULL, axes TEXT NOT NULL, document TEXT NOT NULL,"
              " submitted TEXT NOT NULL)")
    c.execute('CREATE TABLE runs(sweep_id TEXT NOT NULL, run INTEGER NOT NULL, repetition INTEGER NOT NULL, seed INTEGER NOT NULL,'
              ' frames INTEGER, completed INTEGER NOT NULL, reason TEXT, blocks_placed INTEGER, blocks_total INTEGER,'
              ' stuck_agents INTEGER, failure TEXT, attempts INTEGER NOT NULL, wall_seconds REAL, unit TEXT, host TEXT,'
              ' finished_at TEXT, "agents.count", "agents.sensor[block].range", PRIMARY KEY(sweep_id, run))')
    return c


tmp = tempfile.mkdtemp(prefix="ves-report-")
db = os.path.join(tmp, "hand.sqlite")
c = hand_database(db)
c.execute("INSERT INTO sweeps VALUES('abc', 'hand', 'thesis-testcase', 0, 3, 1, 'agents.count,agents.sensor[block].range', '', '2026-01-01')")
# An older sweep in the same file must not be picked by default.
c.execute("INSERT INTO sweeps VALUES('old', 'older', 'thesis-testcase', 0, 3, 1, 'agents.count', '', '2025-01-01')")

A, T1, K = 3000.0, 20000.0, 0.5
expected, run_no = {}, 0
for n in (1, 2, 3, 4, 6, 8):
    for rng in (20, 50):
        centre = A + T1 * math.exp(-K * n) if rng == 50 else 1000.0 * n + 7
        frames = [round(centre) - 10, round(centre), round(centre) + 10] if rng == 50 else [int(1000 * n), int(1000 * n + 7), int(1000 * n + 29)]
        for rep, f in enumerate(frames):
            c.execute("INSERT INTO runs VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                      ("abc", run_no, rep, run_no, f, 1, None, 24, 24, 0, None, 1, 0.1, "u", "h", "t", n, rng))
            run_no += 1
        # One run that hit the frame limit and one that failed: counted, not averaged.
        c.execute("INSERT INTO runs VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                  ("abc", run_no, 3, run_no, 200000, 0, "frame limit", 10, 24, 3, None, 1, 9.0, "u", "h", "t", n, rng))
        run_no += 1
        c.execute("INSERT INTO runs VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                  ("abc", run_no, 4, run_no, None, 0, None, None, None, None, "unit died", 3, 0, "u", "h", "t", n, rng))
        run_no += 1
        expected[(n, rng)] = (statistics.mean(frames), statistics.stdev(frames))
c.commit()
c.close()

out = os.path.join(tmp, "out")
r = run(a.ves, "report", db, "--out", out)
checks.check(r.returncode == 0 and "report of hand (abc)" in r.stdout, f"report runs: {r.stdout} {r.stderr}")
# Again into the same folder (as ./scripts/demo does when run twice): its own
# earlier tables, fits and plots are replaced, nothing is left half-written.
r = run(a.ves, "report", db, "--out", out)
checks.check(r.returncode == 0 and "fits.csv" in r.stdout and not any(f.startswith(".") for f in os.listdir(out)),
             f"a second report into the same folder: {r.returncode} {r.stdout} {r.stderr} {os.listdir(out)}")
table = list(csv.DictReader(open(os.path.join(out, "table.csv"))))
checks.check(len(table) == 12, f"12 cells: {len(table)}")
for row in table:
    key = (int(float(row["agents.count"])), int(float(row["agents.sensor[block].range"])))
    mean, sd = expected[key]
    checks.check(abs(float(row["mean_frames"]) - mean) < 1e-6 and abs(float(row["sd_frames"]) - sd) < 1e-6,
                 f"{key}: mean {row['mean_frames']} sd {row['sd_frames']} vs {mean} {sd}")
    checks.check(row["runs"] == "5" and row["completed"] == "3", f"{key}: 5 runs, 3 completed: {row}")
md = open(os.path.join(out, "table.md")).read()
checks.check("| 4 |" in md and f"{round(expected[(4, 50)][0])} ({round(expected[(4, 50)][1])}) [3/5]" in md,
             f"the Markdown table has the cell and its incomplete count: {md}")
checks.check(open(os.path.join(out, "table.csv")).readline().startswith("agents.count,agents.sensor[block].range,runs,"),
             "table.csv's columns are named after the axis paths")
# This database is of the schema before measures (no metrics table, the
# construction world's columns in runs): it reports as it did, and a measure
# asked of it is refused in one line.
r = run(a.ves, "report", db, "--out", os.path.join(tmp, "metric"), "--metric", "blocks_placed")
checks.check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "has no measures recorded" in r.stderr
             and not os.path.exists(os.path.join(tmp, "metric")), f"--metric on a database from before measures: {r.stderr.strip()}")
# Resumed by this VES, such a sweep has measures for its later runs only: by
# default it is tabulated as before.
before = open(os.path.join(out, "table.csv")).read()
c = sqlite3.connect(db)
c.execute("CREATE TABLE metrics(sweep_id TEXT NOT NULL, run INTEGER NOT NULL, grp TEXT NOT NULL, position INTEGER NOT NULL,"
          " name TEXT NOT NULL, unit TEXT, value REAL, PRIMARY KEY(sweep_id, run, grp, name))")
c.execute("INSERT INTO metrics VALUES('abc', 0, '', 0, 'time_to_completion', 'frames', 1.0)")
c.commit()
c.close()
r = run(a.ves, "report", db, "--out", os.path.join(tmp, "resumed"), "--no-plots")
after = open(os.path.join(tmp, "resumed", "table.csv")).read() if os.path.exists(os.path.join(tmp, "resumed", "table.csv")) else ""
checks.check(r.returncode == 0 and after == before, f"a sweep measured in part reports its frames as before: {r.stderr.strip()}")
fits = {float(f["agents.sensor[block].range"]): f for f in csv.DictReader(open(os.path.join(out, "fits.csv")))}
f50 = fits.get(50.0)
checks.check(f50 is not None and abs(float(f50["A"]) - A) / A < 0.01 and abs(float(f50["T1"]) - T1) / T1 < 0.01
             and abs(float(f50["K"]) - K) / K < 0.01 and float(f50["R2"]) > 0.9999,
             f"the fit recovers A={A} T1={T1} K={K}: {f50}")
# R^2 of the other range, recomputed here from its A, T1, K and the cell means.
f20 = fits.get(20.0)
if f20:
    pts = [(n, expected[(n, 20)][0]) for n in (1, 2, 3, 4, 6, 8)]
    model = lambda n: float(f20["A"]) + float(f20["T1"]) * math.exp(-float(f20["K"]) * n)
    mean_t = statistics.mean(t for _, t in pts)
    r2 = 1 - sum((t - model(n)) ** 2 for n, t in pts) / sum((t - mean_t) ** 2 for _, t in pts)
checks.check(f20 is not None and abs(r2 - float(f20["R2"])) < 1e-6, f"R2 is 1 - SSE/SST of the fitted curve: {f20}")
r = run(a.ves, "report", db, "--out", os.path.join(tmp, "old"), "--sweep", "older", "--no-plots")
checks.check(r.returncode == 2 and "has no runs yet" in r.stderr, f"an empty sweep is a clear error: {r.stderr}")
# A plotting step that fails loses only the plots: the tables are written first.
env = dict(os.environ, VES_PYTHON="/bin/false")
broken = os.path.join(tmp, "broken-plots")
r = subprocess.run([a.ves, "report", db, "--out", broken], capture_output=True, text=True, env=env, timeout=120)
lines = r.stderr.strip().splitlines()
checks.check(r.returncode == 1 and len(lines) == 1 and "fitting script fits.py failed (/bin/false, exit 1" in lines[0] and "tables are written" in lines[0],
             f"a failing fit step (no Python) is reported in one line: {r.returncode} {lines}")
left = sorted(os.listdir(broken)) if os.path.isdir(broken) else []
checks.check(left == ["table.csv", "table.md"], f"the tables survive a failing fit step, nothing else is left: {left}")
# Standard errors of the fit: the clean curve (range 50, +-10 frames around it) is pinned
# down tightly, so each is small against its value and none is infinite.
checks.check(f50 is not None and 0 < float(f50["A_se"]) < 0.01 * A and 0 < float(f50["K_se"]) < 0.01 * K,
             f"standard errors of A and K are given and small for a clean curve: {f50}")
# Too few values of the first axis to fit: a warning instead of an empty fits.csv.
few = os.path.join(tmp, "few.sqlite")
c = sqlite3.connect(few)
for line in sqlite3.connect(db).iterdump():
    if line.startswith(("CREATE TABLE", "INSERT INTO \"sweeps\"")) or (line.startswith("INSERT INTO \"runs\"") and ",1,20);" in line):
        c.execute(line)
c.commit()
c.close()
r = run(a.ves, "report", few, "--out", os.path.join(tmp, "few"))
checks.check(r.returncode == 0 and "warning: no fit" in r.stderr and not os.path.exists(os.path.join(tmp, "few", "fits.csv"))
             and "fits.csv" not in r.stdout, f"one agent count: a warning, no fits.csv: {r.returncode} {r.stdout} {r.stderr}")
r = run(a.ves, "report", os.path.join(tmp, "nope.sqlite"))
checks.check(r.returncode == 2 and "nope.sqlite: no such database" in r.stderr and not os.path.exists(os.path.join(tmp, "nope.sqlite")),
             f"a missing database is a clear error and is not created: {r.stderr}")
# A fine grid (8 x 8): contours, each labelled with its level; no heat map.
fine = os.path.join(tmp, "fine.sqlite")
c = hand_database(fine)
c.execute("INSERT INTO sweeps VALUES('fine', 'fine', 'thesis-testcase', 0, 2, 1, 'agents.count,agents.sensor[block].range', '', '2026-01-01')")
run_no = 0
for n in range(1, 9):
    for rng in range(10, 90, 10):
        for rep in range(2):
            f = round(A + T1 * math.exp(-K * n) * (1 + 20 / rng)) + rep
            c.execute("INSERT INTO runs VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                      ("fine", run_no, rep, run_no, f, 1, None, 24, 24, 0, None, 1, 0.1, "u", "h", "t", n, rng))
            run_no += 1
c.commit()
c.close()
r = run(a.ves, "report", fine, "--out", os.path.join(tmp, "fine"), "--format", "svg")
contour = open(os.path.join(tmp, "fine", "contour.svg")).read() if r.returncode == 0 else ""
# Each level is written on the colour bar once; a labelled contour line writes it again.
labels = [t for t in ("4,000", "5,000", "6,000", "8,000", "10,000", "15,000") if contour.count(f">{t}<") >= 2]
checks.check(r.returncode == 0 and "<image" not in contour and len(labels) >= 3,
             f"an 8 x 8 grid: contours labelled with their levels ({labels}), not a heat map: {r.stderr[-200:]}")

# A measure below 1 keeps its digits: the diffusion robots' mean displacement after 10 s
# (2 x 2 cells of metres, 0.1-0.5) in table.md and on the heat map, not "0 (0)".
def small_sweep(name, scenario_file, repetitions, axes, frames):
    """A sweep of the shipped scenario over axes {path: [values]}, run on one unit; its database."""
    path = os.path.join(tmp, f"{name}.xml")
    lines = "".join(f'  <axis path="{p}">' + "".join(f"<value>{v}</value>" for v in vs) + "</axis>\n" for p, vs in axes.items())
    with open(path, "w") as f:
        f.write(f'<?xml version="1.0"?>\n<sweep name="{name}" scenario="{os.path.join(a.source, "xml/scenarios", scenario_file)}" '
                f'repetitions="{repetitions}" base-seed="1" database="{name}.sqlite">\n{lines}'
                f'  <axis path="run.frames-max"><value>{frames}</value></axis>\n</sweep>\n')
    db = os.path.join(tmp, f"{name}.sqlite")
    r = run(a.ves, "sweep", path, "--units", "1", "--db", db)
    checks.check(r.returncode == 0, f"sweep {name} runs: {r.stderr[-300:]}")
    return db


small = small_sweep("small", "diffusion-100.xml", 2, {"agents.count": [10, 20], "agents.controller.velocity": [0.01, 0.05]}, 100)
r = run(a.ves, "report", small, "--metric", "mean_displacement", "--out", os.path.join(tmp, "small"), "--format", "svg")
md = open(os.path.join(tmp, "small", "table.md")).read() if r.returncode == 0 else ""
rows = [l for l in md.splitlines() if l.startswith("| 10 ") or l.startswith("| 20 ")]
cells = [c.strip() for l in rows for c in l.strip("|").split("|")[1:]]
import re
checks.check(len(cells) == 4 and all(re.fullmatch(r"0\.\d\d \(0\.\d\d\)", c) for c in cells),
             f"table.md shows metres to two places: {cells} {r.stderr[-300:]}")
svg = open(os.path.join(tmp, "small", "contour.svg")).read() if r.returncode == 0 else ""
checks.check(any(svg.count(f">{c.split()[0]}<") for c in cells), f"the heat map writes the cells' values to two places too: {cells}")

# An axis of true/false beside one of numbers, reported by a measure: the measure is
# tabulated (not frames), and every run of a cell having a value (4 of 4, where
# Wilson's bound falls a hair below 1) draws its figure.
rule = small_sweep("rule", "foraging.xml", 4, {"agents.controller.food-rule": ["true", "false"], "agents.count": [5, 10]}, 300)
r = run(a.ves, "report", rule, "--metric", "food_collected", "--out", os.path.join(tmp, "rule"))
md = open(os.path.join(tmp, "rule", "table.md")).read() if os.path.exists(os.path.join(tmp, "rule", "table.md")) else ""
checks.check(r.returncode == 0 and "mean food collected (items)" in md and "frames to completion" not in md
             and os.path.exists(os.path.join(tmp, "rule", "lines.png")),
             f"--metric on a true/false axis: the measure's table and its figure: {r.returncode} {md[:200]!r} {r.stderr[-300:]}")
r = run(a.ves, "report", rule, "--metric", "food_colected", "--out", os.path.join(tmp, "rule2"))
checks.check(r.returncode == 2 and "has no measure 'food_colected'; it has: food_collected" in r.stderr,
             f"an unknown measure on such a sweep is named: {r.stderr.strip()}")
checks.done()
