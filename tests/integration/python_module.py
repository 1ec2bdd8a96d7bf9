#!/usr/bin/env python3
"""The `ves` Python module in the build tree (PYTHONPATH=build/python) and
installed into a prefix: a Simulation stepped to its end gives the frames and
placements `ves run` gives for the same scenario and seed; step() stops at
completion; poses, modes and state() describe the world; bad input raises
ves.Error with the command line's one-line message; the parameter-study
example runs and draws its figure. Remote: ves.connect to a real session on
127.0.0.1 steps, sets, renders, reads events until completion, reports the
session's refusals as ves.Error with code, line and column, and the
remote-control example runs against it."""
import csv
import json
import os
import subprocess
import tempfile

from common import Checks, args, free_port_base, png_pixels, run, start_session, wait_gone, with_preload

a = args()
checks = Checks("python_module")
tmp = tempfile.mkdtemp(prefix="ves-python-")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
build = a.build or os.path.dirname(os.path.dirname(a.ves))


def py(code, pythonpath, *argv, timeout=300):
    env = with_preload(dict(os.environ, PYTHONPATH=pythonpath))
    env.pop("DISPLAY", None)
    return subprocess.run(["/usr/bin/python3", "-c", code, *argv], capture_output=True, text=True, env=env, timeout=timeout)


PROBE = r"""
import json, sys
import numpy as np
import ves
scenario = sys.argv[1]
sim = ves.Simulation(scenario, seed=7, set={"agents.count": 4, "agents.sensor[block].range": 40.0})
out = {"start": sim.frame, "agents": sim.agent_count, "name": sim.scenario}
out["stepped"] = sim.step(100)
out["frame100"] = sim.frame
p = sim.poses
out["poses"] = [list(p.shape), str(p.dtype), bool(np.all(np.abs(p[:, :2]) < 25.5))]
out["modes"] = sim.modes
while not sim.completed and sim.frame < sim.frames_max:
    sim.step(100)
out["end"] = sim.frame
out["completed"] = sim.completed
out["after_end"] = sim.step(50)
out["placements"] = sim.placements.tolist()
st = sim.state()
out["state"] = [st["frame"], st["completed"], st["blocks_placed"], len(st["agents"])]
errors = []
for kwargs in ({"set": {"agents.count": 0}}, {"set": {"agents.nothing": 3}}):
    try:
        ves.Simulation(scenario, **kwargs)
        errors.append(None)
    except ves.Error as e:
        errors.append(str(e))
try:
    ves.Simulation(scenario + ".missing")
    errors.append(None)
except ves.Error as e:
    errors.append(str(e))
out["errors"] = errors
print(json.dumps(out))
"""

r = py(PROBE, os.path.join(build, "python"), scenario)
j = json.loads(r.stdout) if r.returncode == 0 else {}
checks.check(r.returncode == 0, f"the probe runs: {r.stderr.strip()[-400:]}")
if j:
    placements = os.path.join(tmp, "p.csv")
    cli = run(a.ves, "run", scenario, "--json", "--seed", "7", "--set", "agents.count=4", "--set",
              "agents.sensor[block].range=40", "--placements", placements)
    c = json.loads(cli.stdout)
    checks.check(j["start"] == 0 and j["agents"] == 4 and j["name"] == "thesis-testcase", f"loaded: {j['start']} {j['agents']} {j['name']}")
    checks.check(j["stepped"] == 100 and j["frame100"] == 100, f"step(100) runs 100 frames: {j['stepped']} {j['frame100']}")
    checks.check(j["poses"] == [[4, 3], "float64", True], f"poses: 4 x (x, y, heading) inside the arena: {j['poses']}")
    checks.check(len(j["modes"]) == 4 and all(m in ("search", "fetch", "carry", "build", "escape", "wander") for m in j["modes"]),
                 f"modes: {j['modes']}")
    checks.check(j["completed"] and j["end"] == c["frames"], f"run to the end = ves run: {j['end']} vs {c['frames']}")
    checks.check(j["after_end"] == 0, f"step() after completion runs nothing: {j['after_end']}")
    rows = [[int(x) for x in row] for row in list(csv.reader(open(placements)))[1:]]
    checks.check(j["placements"] == rows, "placements equal ves run --placements, row for row")
    checks.check(j["state"] == [c["frames"], True, 24, 4], f"state(): {j['state']}")
    e = j["errors"]
    checks.check(e[0] and "attribute 'count' of <agents> must be at least 1" in e[0] and "\n" not in e[0], f"a bad value: {e[0]}")
    checks.check(e[1] and "agents.nothing" in e[1], f"a bad path: {e[1]}")
    checks.check(e[2] and "thesis-testcase.xml.missing" in e[2], f"a missing file is named: {e[2]}")

# sim.render(): the very image `ves run --snapshot` writes at that frame.
RENDER = r"""
import sys
import numpy as np
import ves
sim = ves.Simulation(sys.argv[1], seed=7, set={"agents.count": 4})
sim.step(500)
img = sim.render("top", (320, 240), "dataline")
np.save(sys.argv[2], img)
errors = []
for args in ((("top", (8, 8)), {}), (("sideways", (320, 240)), {}), (("follow:9", (320, 240)), {})):
    try:
        sim.render(*args[0])
        errors.append(None)
    except ves.Error as e:
        errors.append([e.code, str(e)])
print(repr(errors))
"""
npy = os.path.join(tmp, "render.npy")
r = py(RENDER, os.path.join(build, "python"), scenario, npy)
snap = os.path.join(tmp, "snap.png")
cli = run(a.ves, "run", scenario, "--seed", "7", "--set", "agents.count=4", "--frames-max", "500", "--snapshot", snap,
          "--size", "320x240", "--overlay", "dataline")
checks.check(r.returncode == 0 and os.path.exists(snap), f"render() and --snapshot ran: {r.stderr[-300:]} {cli.stderr}")
if r.returncode == 0 and os.path.exists(snap):
    w, h, rows = png_pixels(open(snap, "rb").read())
    flat = [list(row[i:i + 3]) for row in rows for i in range(0, w * 4, 4)]
    diff = subprocess.run(["/usr/bin/python3", "-c",
                           "import sys, json, numpy as np; a = np.load(sys.argv[1]); b = np.array(json.load(sys.stdin), dtype=np.uint8)"
                           ".reshape(a.shape); print(a.shape, int((a != b).sum()), len(np.unique(a.reshape(-1, 3), axis=0)))", npy],
                          input=json.dumps(flat), capture_output=True, text=True)
    out = diff.stdout.split()
    checks.check(diff.returncode == 0 and out[:3] == ["(240,", "320,", "3)"] and out[3] == "0" and int(out[4]) > 20,
                 f"render() equals the --snapshot PNG pixel for pixel (and is not blank): {diff.stdout} {diff.stderr[-200:]}")
    errs = eval(r.stdout.strip().splitlines()[-1])
    checks.check(all(e and e[0] == 2 for e in errs) and "between (16, 16)" in errs[0][1] and "only 4 agents" in errs[2][1],
                 f"bad sizes and cameras raise ves.Error code 2: {errs}")

# The example, as a user runs it.
png = os.path.join(tmp, "study.png")
env = with_preload(dict(os.environ, PYTHONPATH=os.path.join(build, "python")))
env.pop("DISPLAY", None)
r = subprocess.run(["/usr/bin/python3", os.path.join(a.source, "share/examples/python/parameter_study.py"), scenario, png],
                   capture_output=True, text=True, env=env, timeout=600)
means = [float(line.split()[2]) for line in r.stdout.splitlines() if "agents:" in line]
checks.check(r.returncode == 0 and len(means) == 5 and means[0] > means[2] > means[4], f"parameter_study.py: {r.stdout} {r.stderr[-300:]}")
if os.path.exists(png):
    w, h, px = png_pixels(open(png, "rb").read())
    checks.check(w > 300 and h > 200, f"its figure: {w}x{h}")
else:
    checks.check(False, "parameter_study.py wrote no figure")

# Remote: a real session on loopback.
REMOTE = r"""
import json, sys
import ves
c = ves.connect(sys.argv[1])
out = {"step": c.step(25)}
out["state"] = c.state()["frame"]
c.set("agents.count", 3)
st = c.state()
out["after_set"] = [st["frame"], len(st["agents"])]
png = c.frame("top", (320, 240))
out["png"] = [png[:8] == b"\x89PNG\r\n\x1a\n", len(png)]
events = c.events()
c.start()
kinds = []
for e in events:
    kinds.append(e["kind"])
    if e["kind"] == "completed":
        out["completed_frame"] = int(e["frame"])
        break
out["kinds"] = sorted(set(kinds))
out["wait"] = c.wait_complete(60)
errors = []
for f in (lambda: c.set("agents.count", 0), lambda: c.load(sys.argv[2]), lambda: ves.connect("corbaloc::127.0.0.1:1/Conductor")):
    try:
        f()
        errors.append(None)
    except ves.Error as e:
        errors.append([e.code, e.line, e.column, str(e)])
out["errors"] = errors
out["still"] = c.state()["frame"]
import time
sid = c.submit(sys.argv[3])
deadline = time.monotonic() + 120
while time.monotonic() < deadline:
    job = [j for j in c.jobs() if j["id"] == sid]
    if job and job[0]["state"] == "done":
        break
    time.sleep(0.05)  # polling the engine's jobs document for progress
out["job"] = [job[0]["state"], job[0]["total"], job[0]["done"]] if job else None
print(json.dumps(out))
"""
base = free_port_base(3)
senv = dict(os.environ)
senv.pop("DISPLAY", None)
proc, info = start_session(a.ves, scenario, senv, base)
conductor = f"corbaloc::127.0.0.1:{base}/Conductor"
try:
    sweep = os.path.join(tmp, "tiny.xml")
    open(sweep, "w").write(f'<?xml version="1.0"?>\n<sweep name="tiny" scenario="{scenario}" repetitions="2" '
                           f'database="tiny.sqlite"><axis path="agents.count"><value>8</value></axis></sweep>\n')
    r = py(REMOTE, os.path.join(build, "python"), conductor, os.path.join(a.data, "malformed.xml"), sweep)
    j = json.loads(r.stdout) if r.returncode == 0 and r.stdout.strip() else {}
    checks.check(bool(j), f"the remote probe runs: {r.stderr.strip()[-400:]}")
    if j:
        checks.check(j["step"] == 25 and j["state"] == 25, f"step(25) through the conductor: {j['step']} {j['state']}")
        checks.check(j["after_set"] == [0, 3], f"set agents.count 3 resets to frame 0 with 3 agents: {j['after_set']}")
        checks.check(j["png"][0] and j["png"][1] > 1000, f"frame() is a PNG: {j['png']}")
        checks.check("attach" in j["kinds"] and j.get("completed_frame") == j["wait"],
                     f"events until completed, attach events among them; wait_complete agrees: {j['kinds']} {j.get('completed_frame')} {j['wait']}")
        e = j["errors"]
        checks.check(e[0] and e[0][0] == 2 and "must be at least 1" in e[0][3], f"a refused set: code 2 and the message: {e[0]}")
        checks.check(e[1] and e[1][0] == 1 and e[1][1] > 0 and e[1][2] > 0 and "malformed.xml" in e[1][3],
                     f"a bad document: code 1 with its line and column: {e[1]}")
        checks.check(e[2] and e[2][0] == 4 and "no conductor answering" in e[2][3], f"nobody at the address: code 4: {e[2]}")
        checks.check(j["still"] == j["wait"], "the session still serves after the refusals")
        checks.check(j["job"] == ["done", "2", "2"] and os.path.exists(os.path.join(tmp, "tiny.sqlite")),
                     f"submit() runs a sweep on the session's engine, jobs() reports it done: {j['job']}")
    png = os.path.join(tmp, "remote.png")
    r = subprocess.run(["/usr/bin/python3", os.path.join(a.source, "share/examples/python/remote_control.py"), conductor, png],
                       capture_output=True, text=True, env=with_preload(dict(senv, PYTHONPATH=os.path.join(build, "python"))), timeout=300)
    checks.check(r.returncode == 0 and "completed at frame" in r.stdout and "blocks placed: 24 of 24" in r.stdout
                 and os.path.getsize(png) > 1000, f"remote_control.py: {r.stdout} {r.stderr[-300:]}")
finally:
    r = run(a.ves, "ctl", "--conductor", conductor, "shutdown")
    proc.wait(timeout=30)
checks.check(proc.returncode is not None, "the session stopped")

# Installed: the module in <prefix>/lib/python3/dist-packages finds the prefix's plugins.
prefix = os.path.join(tmp, "prefix")
r = subprocess.run(["cmake", "--install", build, "--prefix", prefix], capture_output=True, text=True, timeout=300)
checks.check(r.returncode == 0, f"cmake --install: {r.stderr[-300:]}")
r = py("import ves, sys; s = ves.Simulation(sys.argv[1], seed=3); print(s.run(), s.frame)",
       os.path.join(prefix, "lib/python3/dist-packages"), scenario)
cli = run(a.ves, "run", scenario, "--json", "--seed", "3")
checks.check(r.returncode == 0 and r.stdout.split() == ["True", str(json.loads(cli.stdout)["frames"])],
             f"the installed module runs the thesis case as ves run does: {r.stdout} {r.stderr[-300:]}")

# The README's Python session, as written there: each >>> line gives the output shown.
readme = open(os.path.join(a.source, "README.md")).read()
block = readme[readme.index("## Python"):]
block = block[block.index("```\n") + 4:]
block = block[:block.index("```")]
session = "\n".join(block.splitlines()[1:])  # after the PYTHONPATH line
code = f"""
import doctest, os, sys
os.chdir({a.source!r})
test = doctest.DocTestParser().get_doctest({session!r}, {{}}, "README", "README.md", 0)
runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
runner.run(test, out=sys.stdout.write)
print("README:", runner.failures, "of", runner.tries, "failed")
"""
r = py(code, os.path.join(build, "python"))
checks.check(r.returncode == 0 and "README: 0 of " in r.stdout and " 0 of 0 " not in r.stdout,
             f"the README's Python session gives what it shows: {r.stdout[-800:]} {r.stderr[-300:]}")

# A Python without NumPy (here: Debian's, with its site packages left out) is told so
# at import, in one line naming itself and the way out.
env = with_preload(dict(os.environ, PYTHONPATH=os.path.join(build, "python")))
r = subprocess.run(["/usr/bin/python3", "-S", "-c", "import ves"], capture_output=True, text=True, env=env, timeout=60)
last = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else ""
checks.check(r.returncode == 1 and last.startswith("ImportError: ves: this Python (") and "has no NumPy" in last and "/usr/bin/python3" in last,
             f"importing ves without NumPy says so: {last}")
checks.done()
