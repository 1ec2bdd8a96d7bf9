"""What a new user meets in the first hour (issue 33), each point checked on the
real binary: files next to a scenario in a session; a checkpoint continued
alone; picture and film formats by extension; every validation error at once,
in file order; output folders made when missing; databases left as one file;
a run that reached its end exits 0 (--require-complete for scripts that need
completion); sweeps take --set."""
import json
import os
import shutil
import sqlite3
import subprocess
import tempfile

from common import free_port_base, read_until, Checks, args, run

a = args()
checks = Checks("first_hour")
src = a.source
scenario = os.path.join(src, "xml/scenarios/thesis-testcase.xml")
tmp = tempfile.mkdtemp(prefix="ves-first-hour-")


def ves(*argv, cwd=tmp, timeout=600, env=None):
    e = dict(os.environ if env is None else env)
    e.pop("DISPLAY", None)
    return subprocess.run([a.ves, *argv], capture_output=True, text=True, timeout=timeout, cwd=cwd, env=e)


# A user's own scenario with its shape file beside it, in a folder of its own.
mine = os.path.join(tmp, "mine")
os.makedirs(mine)
with open(os.path.join(mine, "tee.shape"), "w") as f:
    f.write("###S###\n...#...\n...#...\n")
text = open(scenario).read().replace('file="diamond-3.shape"', 'file="tee.shape"')
text = text.replace('<blocks count="24"', '<blocks count="8"').replace('<agents count="24"', '<agents count="4"')
tee = os.path.join(mine, "tee.xml")
with open(tee, "w") as f:
    f.write(text)
r = ves("run", tee, "--json")
checks.check(r.returncode == 0 and '"completed":true' in r.stdout, f"ves run of a scenario with its own shape: {r.stdout} {r.stderr}")

# 1. The same scenario in a session and through ctl load, from another folder.
base = free_port_base(3)
env = dict(os.environ, VES_CONDUCTOR=f"corbaloc::127.0.0.1:{base}/Conductor")
env.pop("DISPLAY", None)
session = subprocess.Popen([a.ves, "session", tee, "--port-base", str(base)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, env=env, cwd=tmp)
try:
    read_until(session, "session ready")
    step = ves("ctl", "step", "20000", env=env)
    checks.check("frame " in step.stdout, f"a session of a scenario with a shape next to it runs: {step.stdout} {step.stderr}")
    state = ves("ctl", "state", env=env).stdout
    checks.check(' completed="true"' in state, "and builds the tee")
    load = ves("ctl", "load", os.path.relpath(tee, tmp), env=env)
    checks.check(load.returncode == 0, f"ctl load of it (a relative path): {load.stderr}")
    broken = os.path.join(mine, "broken.xml")
    with open(broken, "w") as f:
        f.write(text.replace('file="tee.shape"', 'file="missing.shape"'))
    bad = ves("ctl", "load", broken, "--no-check", env=env)
    lines = bad.stderr.strip().splitlines()
    checks.check(bad.returncode == 2 and len(lines) == 1 and broken in lines[0] and "load request" not in lines[0] and
                 "missing.shape" in lines[0], f"a refused load names the file, not 'load request': {lines}")
    checks.check(ves("ctl", "state", env=env).returncode == 0, "and the session keeps serving")
finally:
    ves("ctl", "shutdown", env=env)
    session.wait(timeout=60)

# ... and in a sweep, whose units find the shape where the scenario is.
with open(os.path.join(mine, "tee-sweep.xml"), "w") as f:
    f.write('<sweep name="tee" scenario="tee.xml" repetitions="2" base-seed="1" database="tee.sqlite">'
            '<axis path="agents.count"><value>1</value><value>2</value></axis></sweep>')
r = ves("validate", tee, os.path.join(mine, "tee-sweep.xml"))
checks.check(r.returncode == 0 and r.stdout.count(": ok (") == 2, f"ves validate finds the shape beside the scenario: {r.stdout} {r.stderr}")
r = ves("sweep", os.path.join(mine, "tee-sweep.xml"), "--units", "1")
checks.check(r.returncode == 0 and "4 runs (4 run now, 0 already done, 0 failed" in r.stdout,
             f"a sweep of a scenario with its own shape: {r.stdout[-300:]} {r.stderr[-300:]}")

# 2. A checkpoint continued alone, or with its scenario (its seed need not be repeated).
r = ves("run", scenario, "--seed", "21", "--checkpoint-every", "1000", "--checkpoint", "ck", "--placements", "whole.csv")
checks.check(r.returncode == 0, f"a run with checkpoints: {r.stderr}")
alone = ves("run", "--restore", "ck/checkpoint-000001000.xml", "--placements", "alone.csv")
checks.check(alone.returncode == 0 and "seed 21" in alone.stdout, f"--restore alone continues the run: {alone.stdout} {alone.stderr}")
again = ves("run", scenario, "--restore", "ck/checkpoint-000001000.xml", "--placements", "again.csv")
checks.check(again.returncode == 0, f"--restore with the scenario, without repeating --seed: {again.stderr}")
whole = open(os.path.join(tmp, "whole.csv")).read()
checks.check(os.path.exists(os.path.join(tmp, "alone.csv")) and open(os.path.join(tmp, "alone.csv")).read() == whole and
             open(os.path.join(tmp, "again.csv")).read() == whole, "both give the uninterrupted run's placements")
other = ves("run", scenario, "--restore", "ck/checkpoint-000001000.xml", "--set", "agents.count=4")
checks.check(other.returncode == 2 and "agents.count is 24 in the checkpoint, 4 here" in other.stderr,
             f"another value is named: {other.stderr.strip()}")
nothing = ves("run")
checks.check(nothing.returncode == 2 and "--restore" in nothing.stderr, f"no scenario and no checkpoint: {nothing.stderr.strip()}")

# 4. Formats follow the extension, or are refused before anything runs.
r = ves("run", scenario, "--snapshot", "s.jpg", "--size", "160x120", "--frames-max", "50")
head = open(os.path.join(tmp, "s.jpg"), "rb").read(64) if os.path.exists(os.path.join(tmp, "s.jpg")) else b""
checks.check(r.returncode == 0 and head.startswith(b"\xff\xd8") and b"Software: VES" in head, f"--snapshot x.jpg is a JPEG: {head[:4]!r}")
r = ves("run", scenario, "--snapshot", "s.jpg", "--size", "160x120", "--frames-max", "50")
checks.check(r.returncode == 0, f"and VES knows it as its own the second time: {r.stderr}")
for name, container in [("f.avi", "avi"), ("f.mkv", "matroska"), ("f.webm", "matroska,webm")]:
    r = ves("run", scenario, "--record", name, "--size", "160x120", "--frames-max", "60")
    probe = subprocess.run(["ffprobe", "-v", "error", "-show_entries", "format=format_name", "-of", "csv=p=0", os.path.join(tmp, name)],
                           capture_output=True, text=True)
    checks.check(r.returncode == 0 and container in probe.stdout, f"--record {name} is {container}: {probe.stdout.strip()} {r.stderr}")
    r = ves("run", scenario, "--record", name, "--size", "160x120", "--frames-max", "60")
    checks.check(r.returncode == 0, f"--record {name} again replaces VES's own film: {r.stderr}")
for opt, name, words in [("--snapshot", "s.bmp", "'.bmp' is not a picture format VES writes"),
                         ("--record", "f.gif", "'.gif' is not a film format VES writes")]:
    r = ves("run", scenario, opt, os.path.join(tmp, name))
    checks.check(r.returncode == 2 and words in r.stderr and len(r.stderr.strip().splitlines()) == 1 and
                 not os.path.exists(os.path.join(tmp, name)), f"{opt} {name} refused in one line: {r.stderr.strip()}")

# 6. Every schema error at once, in file order; then every plugin error.
bad = open(scenario).read()
bad = bad.replace('frames-max="200000"', 'frames-max="x"').replace('<agents count="24" size="1"', '<agents count="zero" size="-1"')
bad = bad.replace('mass="1" friction="0.5" restitution="0"', 'mass="-1" friction="0.5" restitution="0"')
with open(os.path.join(tmp, "bad.xml"), "w") as f:
    f.write(bad)
r = ves("validate", "bad.xml")
lines = r.stderr.strip().splitlines()
positions = [tuple(int(n) for n in l.split(":")[2:4]) for l in lines[:-1]]
checks.check(r.returncode == 2 and len(lines) == 5 and lines[-1] == "ves: bad.xml: 4 errors" and positions == sorted(positions) and
             "frames-max" in lines[0] and "mass" in lines[1] and "count" in lines[2] and "size" in lines[3],
             f"four schema errors in file order: {lines}")
plug = open(scenario).read().replace('speed="4"', 'speed="-4"').replace('range="72.12"', 'range="-3"').replace('plugin="perimeter"', 'plugin="perimetre"')
with open(os.path.join(tmp, "plug.xml"), "w") as f:
    f.write(plug)
r = ves("validate", "plug.xml")
lines = r.stderr.strip().splitlines()
checks.check(r.returncode == 2 and len(lines) == 4 and "'speed'" in lines[0] and "'range'" in lines[1] and "perimetre" in lines[2],
             f"three plugin errors in file order: {lines}")

# 7. Output folders are made when missing (their parent must exist); files into a missing folder are refused.
r = ves("sweep", os.path.join(src, "xml/sweeps/thesis-quick.xml"), "--db", "q.sqlite", "--units", "2", "--set", "agents.sensor[site].rate=0.3")
checks.check(r.returncode == 0, f"a sweep with --set: {r.stderr[-300:]}")
r = ves("report", "q.sqlite", "--out", "report/")
checks.check(r.returncode == 0 and os.path.exists(os.path.join(tmp, "report", "table.md")), f"--out report/ is made: {r.stderr}")
# 12. Figures: a coarse grid is a heat map with its values; lines show on white; any of three formats.
r = ves("report", "q.sqlite", "--out", "figures", "--format", "svg")
figures = os.path.join(tmp, "figures")
svg = lambda name: open(os.path.join(figures, name)).read() if os.path.exists(os.path.join(figures, name)) else ""
table = {(row.split(",")[0], row.split(",")[1]): row.split(",")[4] for row in open(os.path.join(figures, "table.csv")).read().splitlines()[1:]} \
    if os.path.exists(os.path.join(figures, "table.csv")) else {}
one = next(iter(table.values()), "0")
checks.check(r.returncode == 0 and "contour.svg side-views.svg fits.svg" in r.stdout, f"--format svg: {r.stdout} {r.stderr}")
checks.check(f"{round(float(one)):,}" in svg("contour.svg") and "<image" in svg("contour.svg"),
             f"a 7 x 3 grid is drawn as a heat map of cells with their values ({round(float(one)):,} written in)")
checks.check("time to completion (frames; 60 frames = 1 s)" in svg("side-views.svg"), "the time axis in words")
checks.check("#fde725" not in svg("side-views.svg") and "#fde725" not in svg("fits.svg"), "no line in viridis' pale yellow")
fits_rows = open(os.path.join(figures, "fits.csv")).read().splitlines() if os.path.exists(os.path.join(figures, "fits.csv")) else []
checks.check(fits_rows and fits_rows[0].endswith(",note") and all("only 7 points for 3 parameters" in l for l in fits_rows[1:]) and
             "R² means little" in svg("fits.svg") and "R²=1.000" not in svg("fits.svg"),
             f"a fit of 7 points for 3 parameters carries a warning in fits.csv and the figure: {fits_rows[:2]}")
r = ves("report", "q.sqlite", "--out", "figures-pdf", "--format", "pdf")
pdf = os.path.join(tmp, "figures-pdf", "contour.pdf")
checks.check(r.returncode == 0 and os.path.exists(pdf) and open(pdf, "rb").read(5) == b"%PDF-", f"--format pdf: {r.stderr}")
r = ves("report", "q.sqlite", "--out", "figures-x", "--format", "bmp")
checks.check(r.returncode == 2 and not os.path.exists(os.path.join(tmp, "figures-x")), f"--format bmp refused: {r.stderr.strip()}")
r = ves("report", "q.sqlite", "--out", "no/such/report")
checks.check(r.returncode == 2 and "folder 'no/such' does not exist" in r.stderr, f"--out under a missing folder: {r.stderr.strip()}")
r = ves("run", scenario, "--frames-max", "20", "--frames", "fr/", "--every", "10", "--size", "64x48")
checks.check(r.returncode == 0 and sorted(os.listdir(os.path.join(tmp, "fr"))) == ["frame-00000010.png", "frame-00000020.png"],
             f"--frames fr/ is made: {r.stderr}")
r = ves("run", scenario, "--frames-max", "20", "--placements", "nowhere/p.csv")
checks.check(r.returncode == 2 and "nowhere" in r.stderr and not os.path.exists(os.path.join(tmp, "nowhere")),
             f"a file into a missing folder is refused: {r.stderr.strip()}")

# 8. Databases at rest are one file.
checks.check(not [f for f in os.listdir(tmp) if f.endswith(("-wal", "-shm"))], f"no -wal/-shm after sweep and report: {os.listdir(tmp)}")
# 15. The sweep's --set reached its runs (another sweep id than without it).
r = ves("report", "q.sqlite", "--out", "report2")
documents = [row[0] for row in sqlite3.connect(f"file:{os.path.join(tmp, 'q.sqlite')}?mode=ro", uri=True).execute("SELECT document FROM sweeps")]
checks.check(len(documents) == 1 and 'rate="0.3"' in documents[0], "the sweep's scenario carries the --set value")
checks.check(r.returncode == 0, f"the --set sweep reports: {r.stderr}")
bad_set = ves("sweep", os.path.join(src, "xml/sweeps/thesis-quick.xml"), "--db", "q2.sqlite", "--set", "agents.sensor[site].rate=-1")
checks.check(bad_set.returncode == 2 and bad_set.stderr.startswith("ves: --set agents.sensor[site].rate=-1: ") and
             not os.path.exists(os.path.join(tmp, "q2.sqlite")), f"a bad sweep --set is blamed on itself: {bad_set.stderr.strip()}")

# 14. A run that reached its end did what was asked.
r = ves("run", scenario, "--frames-max", "100")
checks.check(r.returncode == 0 and "not completed" in r.stdout and "reason: frame limit 100 reached" in r.stdout,
             f"a run to its frame limit exits 0 and says so: {r.returncode} {r.stdout}")
r = ves("run", scenario, "--frames-max", "100", "--require-complete")
checks.check(r.returncode == 1 and "--require-complete" in r.stdout, f"--require-complete makes it exit 1: {r.returncode} {r.stdout}")
film = subprocess.run(["bash", "-c", f"set -e; '{a.ves}' run '{scenario}' --record short.mp4 --frames-max 120 --size 96x64 >/dev/null; echo after"],
                      capture_output=True, text=True, cwd=tmp, timeout=300)
checks.check(film.returncode == 0 and film.stdout.strip() == "after", f"a short film does not stop a set -e script: {film.stderr}")

# 13. The trace has each robot's heading.
r = ves("run", os.path.join(src, "xml/scenarios/diffusion-100.xml"), "--frames-max", "40", "--trace", "t.csv")
rows = [l.split(",") for l in open(os.path.join(tmp, "t.csv")).read().splitlines()] if r.returncode == 0 else [[]]
checks.check(rows[0] == ["frame", "agent", "x", "y", "mode", "turning", "heading"],
             f"--trace names its columns (the diffusion controller's measure 'turning' among them), heading last: {rows[0]}")
turning = {row[5] for row in rows[1:]}
checks.check(turning == {"0", "1"}, f"and each robot's value of it: {turning}")
r = ves("run", os.path.join(src, "xml/scenarios/diffusion-100.xml"), "--frames-max", "40", "--trace", "t2.csv", "--trace-columns", "mean_displacement")
rows = [l.split(",") for l in open(os.path.join(tmp, "t2.csv")).read().splitlines()] if r.returncode == 0 else [[]]
checks.check(rows[0] == ["frame", "agent", "x", "y", "mode", "mean_displacement", "heading"] and float(rows[-1][5]) > 0,
             f"--trace-columns picks the agent measures traced: {rows[0]} {rows[-1]}")
r = ves("run", os.path.join(src, "xml/scenarios/diffusion-100.xml"), "--trace", "t3.csv", "--trace-columns", "food")
checks.check(r.returncode == 2 and "'food' is not an agent measure of this run (it has: mean_displacement, turning)" in r.stderr
             and not os.path.exists(os.path.join(tmp, "t3.csv")), f"an unknown trace column is refused before the run: {r.stderr.strip()}")
turned = {}
for row in rows[1:]:
    turned.setdefault(row[1], set()).add(row[6])
checks.check(len(turned) == 100 and sum(len(h) > 1 for h in turned.values()) > 5 and
             all(-3.15 <= float(row[6]) <= 3.15 for row in rows[1:]), "headings in radians, and turning robots' change")

# Stuck agents are counted in body lengths: healthy 0.17 m robots are not stuck; robots that never move are.
r = ves("run", os.path.join(src, "xml/scenarios/diffusion-100.xml"), "--frames-max", "1200", "--json")
checks.check(r.returncode == 0 and json.loads(r.stdout)["stuck_agents"] <= 5, f"diffusion robots wandering are not stuck: {r.stdout[:200]}")
r = ves("run", scenario, "--frames-max", "700", "--set", "agents.controller.speed=0", "--json")
checks.check(r.returncode == 0 and json.loads(r.stdout)["stuck_agents"] == 0, f"builders told to stand still are not stuck: {r.stdout[:200]}")
# Robots driving into a wall for ever are (a Python controller: both wheels ahead, all facing east at the east wall).
with open(os.path.join(tmp, "push.py"), "w") as f:
    f.write("class Push:\n    def control(self, frame, sensors, actuators, modes):\n        actuators['wheels'][:] = 0.05\n")
pushing = open(os.path.join(src, "xml/scenarios/diffusion-100.xml")).read()
pushing = pushing.replace('<controller plugin="diffusion" alpha="7.5" delta="0.1" velocity="0.05"/>',
                          f'<controller plugin="python" script="{os.path.join(tmp, "push.py")}"/>')
pushing = pushing.replace('<agents count="100"', '<agents count="3"').replace('boxes="10"', 'boxes="0"').replace('cylinders="10"', 'cylinders="0"')
pushing = pushing.replace('</agents>', '<pose x="4.9" y="-2" heading="0"/><pose x="4.9" y="0" heading="0"/><pose x="4.9" y="2" heading="0"/></agents>')
with open(os.path.join(tmp, "push.xml"), "w") as f:
    f.write(pushing)
r = ves("run", os.path.join(tmp, "push.xml"), "--frames-max", "700", "--json")
checks.check(r.returncode == 0 and json.loads(r.stdout)["stuck_agents"] == 3, f"robots driving into a wall are stuck: {r.stdout[:200]} {r.stderr[-200:]}")
# Robots circling on the spot (as flockers hover round a light) end where they began but
# cover the path they ask for: not stuck. Wheels 0.05 and -0.03 m/s: 1 cm/s ahead, turning
# at 0.57 rad/s, a circle 3.5 cm across, so 600 frames move each less than its own size.
with open(os.path.join(tmp, "circle.py"), "w") as f:
    f.write("class Circle:\n    def control(self, frame, sensors, actuators, modes):\n        actuators['wheels'][:] = [0.05, -0.03]\n")
circling = pushing.replace(os.path.join(tmp, "push.py"), os.path.join(tmp, "circle.py"))
circling = circling.replace('<pose x="4.9" y="-2" heading="0"/><pose x="4.9" y="0" heading="0"/><pose x="4.9" y="2" heading="0"/>',
                            '<pose x="0" y="-2" heading="0"/><pose x="0" y="0" heading="0"/><pose x="0" y="2" heading="0"/>')
with open(os.path.join(tmp, "circle.xml"), "w") as f:
    f.write(circling)
r = ves("run", os.path.join(tmp, "circle.xml"), "--frames-max", "700", "--json")
checks.check(r.returncode == 0 and json.loads(r.stdout)["stuck_agents"] == 0, f"robots circling on the spot are not stuck: {r.stdout[:200]} {r.stderr[-200:]}")

shutil.rmtree(tmp, ignore_errors=True)
checks.done()
