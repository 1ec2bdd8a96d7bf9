#!/usr/bin/env python3
"""ves sweep and ves report end to end on real engines and units on loopback:
thesis-quick gives 105 rows; 1 and 2 units give identical rows; a unit killed
mid-sweep loses nothing; an engine killed mid-sweep loses nothing committed and
--resume finishes without redoing; bad sweeps are refused before any run; the
report's PNGs show data."""
import os
import re
import signal
import sqlite3
import subprocess
import tempfile
import time

from common import Checks, args, png_pixels, run, sweep_count as count, sweep_rows as rows

a = args()
checks = Checks("sweeps")
tmp = tempfile.mkdtemp(prefix="ves-sweeps-")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
env = dict(os.environ)
env.pop("DISPLAY", None)
TIMING = {"wall_seconds", "unit", "host", "finished_at"}


def write_sweep(name, body, reps=2, extra=""):
    path = os.path.join(tmp, name + ".xml")
    with open(path, "w") as f:
        f.write(f'<?xml version="1.0"?>\n<sweep name="{name}" scenario="{scenario}" repetitions="{reps}" '
                f'base-seed="5" database="{name}.sqlite" {extra}>\n{body}\n</sweep>\n')
    return path


def start(sweep, *extra):
    p = subprocess.Popen([a.ves, "sweep", sweep, *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=env, cwd=tmp)
    pids = {"unit": []}
    while True:  # the pids come first, then the sweep line
        line = p.stdout.readline()
        if not line:
            break
        key, _, value = line.strip().partition(" ")
        if key == "engine-pid":
            pids["engine"] = int(value)
        elif key == "unit-pid":
            pids["unit"].append(int(value))
        elif key == "sweep":
            break
    return p, pids


def wait_rows(db, n, proc, timeout=120):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if count(db) >= n:
            return True
        time.sleep(0.05)  # polling the database for progress, not standing in for it
    return False


def alive(pid):
    try:
        os.kill(pid, 0)
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except (ProcessLookupError, FileNotFoundError):
        return False


procs = []
try:
    # thesis-quick end to end: exactly 105 rows, then the report.
    quick_db = os.path.join(tmp, "quick.sqlite")
    t0 = time.monotonic()
    r = subprocess.run([a.ves, "sweep", os.path.join(a.source, "xml/sweeps/thesis-quick.xml"), "--db", quick_db,
                        "--units", "2"], capture_output=True, text=True, timeout=900, env=env, cwd=tmp)
    quick_s = time.monotonic() - t0
    print(f"thesis-quick: {quick_s:.1f} s wall with 2 units")
    checks.check(r.returncode == 0 and "105 runs (105 run now, 0 already done, 0 failed" in r.stdout,
                 f"thesis-quick completes: {r.returncode} {r.stdout} {r.stderr[-500:]}")
    q = rows(quick_db)
    checks.check(len(q) == 105 and len({x["run"] for x in q}) == 105, f"105 run rows: {len(q)}")
    checks.check(all(x["completed"] == 1 and x["failure"] is None for x in q), "every quick run completed")
    checks.check({x["agents.count"] for x in q} == {1, 2, 4, 8, 12, 16, 24} and
                 {x["agents.sensor[block].range"] for x in q} == {10, 40, 70}, "the axis values are columns")
    # The row for a run matches ves run of the same scenario with the recorded seed.
    probe = next(x for x in q if x["agents.count"] == 4 and x["agents.sensor[block].range"] == 40)
    r = run(a.ves, "run", scenario, "--set", "agents.count=4", "--set", "agents.sensor[block].range=40",
            "--seed", str(probe["seed"]), "--json")
    checks.check(f'"frames":{probe["frames"]},' in r.stdout, f"a sweep row equals ves run with its seed: {probe} {r.stdout}")
    # Re-running the same sweep on the same database does nothing new.
    r = subprocess.run([a.ves, "sweep", os.path.join(a.source, "xml/sweeps/thesis-quick.xml"), "--db", quick_db,
                        "--units", "1"], capture_output=True, text=True, timeout=300, env=env, cwd=tmp)
    checks.check(r.returncode == 0 and "(0 run now, 105 already done" in r.stdout and count(quick_db) == 105,
                 f"a re-run skips finished runs: {r.stdout}")

    out = os.path.join(tmp, "report")
    r = run(a.ves, "report", quick_db, "--out", out)
    checks.check(r.returncode == 0, f"ves report: {r.stdout} {r.stderr}")
    for png in ("contour.png", "side-views.png", "fits.png"):
        path = os.path.join(out, png)
        if not os.path.exists(path):
            checks.check(False, f"{png} written")
            continue
        w, h, px = png_pixels(open(path, "rb").read())
        colours, inked = set(), 0
        for y in range(0, h, 3):
            row = px[y]
            for x in range(0, w * 4, 12):
                c = bytes(row[x:x + 3])
                colours.add(c)
                inked += c != b"\xff\xff\xff"
        total = len(range(0, h, 3)) * len(range(0, w * 4, 12))
        # Data, not an empty frame: many colours (a colour map, several curves) and real ink.
        checks.check(len(colours) > 40 and inked > total * 0.05, f"{png} shows data: {len(colours)} colours, {inked}/{total} inked")
    fits = open(os.path.join(out, "fits.csv")).read().splitlines()
    checks.check(fits[0] == "agents.sensor[block].range,A,T1,K,R2,points,A_se,T1_se,K_se,note" and len(fits) == 4,
                 f"a fit per range, with standard errors: {fits}")
    print("\n".join(fits))

    # 1 unit and 2 units: the same rows apart from timing, unit and host.
    body = ('<axis path="agents.count"><value>2</value><value>6</value></axis>'
            '<axis path="agents.sensor[block].range" from="30" to="60" step="30"/>')
    small = write_sweep("small", body, reps=3)
    r1 = subprocess.run([a.ves, "sweep", small, "--units", "1", "--db", "one.sqlite"], capture_output=True, text=True, timeout=300, env=env, cwd=tmp)
    r2 = subprocess.run([a.ves, "sweep", small, "--units", "2", "--db", "two.sqlite"], capture_output=True, text=True, timeout=300, env=env, cwd=tmp)
    one, two = rows(os.path.join(tmp, "one.sqlite")), rows(os.path.join(tmp, "two.sqlite"))
    strip = lambda rs: [{k: v for k, v in x.items() if k not in TIMING} for x in rs]
    checks.check(r1.returncode == 0 and r2.returncode == 0 and len(one) == 12, f"both sweeps ran: {r1.stderr[-300:]} {r2.stderr[-300:]}")
    checks.check(strip(one) == strip(two), "1 unit and 2 units give identical rows")
    checks.check(len({x["unit"] for x in two}) == 2, f"both units worked: {set(x['unit'] for x in two)}")
    checks.check(len({x["seed"] for x in one}) == 12, "every run has its own seed")

    # Progress: plain lines when not a terminal, a live bar on one (script gives it a pty).
    checks.check(re.search(r"sweep: 12/12 runs .* runs/s .*ETA .*failed 0", r1.stderr) is not None,
                 f"plain progress lines off a terminal: {r1.stderr[-300:]}")
    tty = subprocess.run(["script", "-qec", f"{a.ves} sweep {small} --units 1 --db tty.sqlite", "/dev/null"],
                         capture_output=True, timeout=300, env=env, cwd=tmp)  # bytes: keep the \r
    shown = tty.stdout.decode(errors="replace")
    checks.check(tty.returncode == 0 and re.search(r"\r\[#{30}\] 12/12 runs", shown) is not None,
                 f"a live bar on a terminal: {shown[-300:]!r}")

    # A unit killed with SIGKILL mid-sweep: the sweep completes, each run recorded once.
    long_body = '<axis path="agents.count"><value>24</value></axis>'
    kill_unit = write_sweep("kill-unit", long_body, reps=16)
    db = os.path.join(tmp, "kill-unit.sqlite")
    p, pids = start(kill_unit, "--units", "2")
    procs.append(p)
    checks.check(wait_rows(db, 2, p), "runs are being committed")
    maps = open(f"/proc/{pids['unit'][0]}/maps").read()
    checks.check("libosg" not in maps and "OSMesa" not in maps and "libves_render" not in maps,
                 "a working unit has no rendering library loaded")
    os.kill(pids["unit"][0], signal.SIGKILL)  # 24-agent runs take ~0.4 s: it dies with one in hand
    out_, err = p.communicate(timeout=300)
    rs = rows(db)
    m = re.search(r"(\d+) retried", out_)
    checks.check(p.returncode == 0 and "16 runs (16 run now, 0 already done, 0 failed" in out_, f"the sweep completes: {out_} {err[-400:]}")
    checks.check(len(rs) == 16 and len({x["run"] for x in rs}) == 16 and all(x["attempts"] >= 1 for x in rs),
                 f"every run recorded exactly once: {len(rs)}")
    checks.check(m and int(m.group(1)) >= 1 and any(x["attempts"] == 2 for x in rs),
                 f"the killed unit's run was re-queued and run again: {out_}")

    # The engine killed with SIGKILL mid-sweep, then --resume: nothing committed lost or redone.
    kill_ce = write_sweep("kill-ce", long_body, reps=20)
    db = os.path.join(tmp, "kill-ce.sqlite")
    p, pids = start(kill_ce, "--units", "2")
    procs.append(p)
    checks.check(wait_rows(db, 4, p), "runs are being committed")
    os.kill(pids["engine"], signal.SIGKILL)
    out_, err = p.communicate(timeout=120)
    checks.check(p.returncode == 1 and "--resume" in err, f"ves sweep says the engine died and how to go on: {err[-400:]}")
    before = rows(db)
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and any(alive(u) for u in pids["unit"]):
        time.sleep(0.1)
    checks.check(not any(alive(u) for u in pids["unit"]), "units leave when their engine is gone")
    r = subprocess.run([a.ves, "sweep", kill_ce, "--units", "2", "--resume"], capture_output=True, text=True, timeout=300, env=env, cwd=tmp)
    after = rows(db)
    checks.check(r.returncode == 0 and f"({20 - len(before)} run now, {len(before)} already done, 0 failed" in r.stdout,
                 f"--resume does only the rest: {len(before)} before; {r.stdout} {r.stderr[-300:]}")
    by_run = {x["run"]: x for x in after}
    checks.check(len(after) == 20 and len(by_run) == 20, f"all 20 runs recorded once: {len(after)}")
    checks.check(all(by_run[x["run"]] == x for x in before), "runs committed before the kill are untouched (not redone)")

    # Bad sweeps are refused before any run starts, naming where.
    cases = [
        ("unknown-axis", write_sweep("unknown-axis", '<axis path="agents.sonar.range"><value>3</value></axis>'),
         r"unknown-axis\.xml:\d+:\d+: axis agents\.sonar\.range"),
        ("empty-axis", write_sweep("empty-axis", '<axis path="agents.count" from="5" to="1"/>'),
         r"empty-axis\.xml:\d+:\d+: axis agents\.count has no values"),
        ("empty-list", write_sweep("empty-list", '<axis path="agents.count"></axis>'),
         r"empty-list\.xml:\d+:\d+: axis agents\.count has no values"),
        ("bad-value", write_sweep("bad-value", '<axis path="agents.sensor[block].range"><value>-4</value></axis>'),
         r"bad-value\.xml:\d+:\d+: axis agents\.sensor\[block\]\.range value -4"),
    ]
    missing = os.path.join(tmp, "missing-scenario.xml")
    with open(missing, "w") as f:
        f.write('<sweep name="missing" scenario="no/such/scenario.xml" database="missing.sqlite"/>')
    cases.append(("missing", missing, r"missing-scenario\.xml:1:\d+: scenario \"no/such/scenario\.xml\" cannot be read"))
    for name, path, pattern in cases:
        r = subprocess.run([a.ves, "sweep", path], capture_output=True, text=True, timeout=60, env=env, cwd=tmp)
        lines = r.stderr.strip().splitlines()
        checks.check(r.returncode == 2 and len(lines) == 1 and re.search(pattern, lines[0]) is not None,
                     f"{name}: one clear line, exit 2: {r.returncode} {r.stderr}")
        checks.check(not os.path.exists(os.path.join(tmp, name + ".sqlite")) and "engine-pid" not in r.stdout,
                     f"{name}: no database, no servers started")
    r = subprocess.run([a.ves, "sweep", small, "--resume", "--db", "never.sqlite"], capture_output=True, text=True, timeout=60, env=env, cwd=tmp)
    checks.check(r.returncode == 2 and "nothing to resume" in r.stderr, f"--resume without a database: {r.stderr}")
finally:
    for p in procs:
        if p.poll() is None:
            p.kill()
checks.done()
