"""A scenario that names Python is code (issue: Hardening III). No client of a
session makes it run a script it chose (ctl load, set, submit, restore: a
marker file never appears), `ves validate` compiles without running, the
allowed folders (the session's scenario folder, --scripts) work; a script
cannot hang, end or fork a server or a run (pause interrupts an endless
control(), a sweep's run-timeout fails the run and the sweep ends, os._exit
and os.fork are refused in one line); print() never reaches VES's standard
output; bad measures, writeable sensors, resized arrays and complex commands
are refused in one line; counts, energies and rates past their range are
refused. The scripts are tests/data/hostile-python/."""
import json
import os
import shutil
import sqlite3
import subprocess
import tempfile
import time

from common import Checks, args, free_port_base, process_gone, run, start_session, wait_gone, with_preload

a = args()
a.ves = os.path.abspath(a.ves)
source = os.path.abspath(a.source)
checks = Checks("hostile_python")
tmp = tempfile.mkdtemp(prefix="ves-hostile-python-")
scripts = os.path.join(source, "tests/data/hostile-python")
base_xml = open(os.path.join(source, "share/examples/python-controllers/diffusion-100.xml")).read()


def folder(name):
    d = os.path.join(tmp, name)
    os.makedirs(d, exist_ok=True)
    for f in os.listdir(scripts):
        if f.endswith(".py"):
            shutil.copy(os.path.join(scripts, f), d)
    return d


def scenario(where, name, script, cls, extra="", count=5, frames=200):
    text = base_xml.replace('script="diffusion.py" class="Diffusion" alpha="7.5" delta="0.1" velocity="0.05"',
                            f'script="{script}" class="{cls}" {extra}')
    text = text.replace('count="100"', f'count="{count}"').replace('frames-max="1000"', f'frames-max="{frames}"')
    text = text.replace('name="diffusion-100-python"', f'name="{os.path.splitext(name)[0]}"')
    path = os.path.join(where, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def ran(where, script="marker.py"):
    return os.path.exists(os.path.join(where, "RAN-" + script))


def forget_run(where, script="marker.py"):
    if ran(where, script):
        os.remove(os.path.join(where, "RAN-" + script))


def one_line(r):
    lines = r.stderr.strip().splitlines()
    return len(lines) == 1 and lines[0].startswith("ves: ")


allowed, outside, extra_dir = folder("allowed"), folder("outside"), folder("extra")
session_scenario = scenario(allowed, "session.xml", "marker.py", "Marker")

# validate compiles a script, never runs it.
v = run(a.ves, "validate", scenario(outside, "validate.xml", "marker.py", "Marker"))
checks.check(v.returncode == 0 and not ran(outside), f"ves validate: ok without running the script: {v.returncode} {v.stderr.strip()}")
with open(os.path.join(outside, "broken.py"), "w") as f:
    f.write("class Broken:\n    def control(self, frame, sensors, actuators, modes)\n        pass\n")
v = run(a.ves, "validate", scenario(outside, "broken.xml", "broken.py", "Broken"))
checks.check(v.returncode == 2 and "broken.py:2" in v.stderr, f"ves validate: a syntax error is still found: {v.stderr.strip()}")

# A checkpoint edited to point at another folder: refused before its script runs.
ok = scenario(outside, "own.xml", "marker.py", "Marker")
forget_run(outside)
ckdir = os.path.join(tmp, "ck")
r = run(a.ves, "run", ok, "--frames-max", "20", "--checkpoint-every", "10", "--checkpoint", ckdir)
forget_run(outside)
cks = sorted(os.listdir(ckdir)) if os.path.isdir(ckdir) else []
checks.check(r.returncode == 0 and cks, f"ves run on the user's own files writes checkpoints: {r.stderr.strip()[-200:]}")
forged = os.path.join(tmp, "forged.xml")
if cks:
    text = open(os.path.join(ckdir, cks[-1])).read()
    with open(forged, "w") as f:
        f.write(text.replace(f'scenario-directory="{outside}"', f'scenario-directory="{extra_dir}"'))
    r = run(a.ves, "run", "--restore", forged)
    checks.check(r.returncode == 2 and one_line(r) and not ran(extra_dir),
                 f"ves run --restore of a checkpoint pointed at another folder: refused, its script not run: {r.returncode} {r.stderr.strip()}")
    r = run(a.ves, "run", "--restore", os.path.join(ckdir, cks[-1]))
    checks.check(r.returncode == 0, f"ves run --restore of the intact checkpoint runs: {r.stderr.strip()[-200:]}")
    forget_run(outside)

# A session: scripts only from its scenario's folder, --scripts and the examples.
env = dict(os.environ)
env.pop("DISPLAY", None)
base = free_port_base(3)
env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{base}/Conductor"
proc, info = start_session(a.ves, session_scenario, env, base, extra=("--scripts", extra_dir))
pids = [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]
ctl = lambda *argv, timeout=60: subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=timeout, env=env)
checks.check(ran(allowed), "session: the scenario it was started with runs its script (its folder is allowed)")

r = ctl("load", scenario(outside, "remote.xml", "marker.py", "Marker"))
checks.check(r.returncode != 0 and "not in a folder this server runs scripts from" in r.stderr and not ran(outside),
             f"ctl load of a scenario beside a script in another folder: refused, not run: {r.stderr.strip()}")
r = ctl("load", scenario(allowed, "absolute.xml", os.path.join(outside, "marker.py"), "Marker"))
checks.check(r.returncode != 0 and not ran(outside), f"ctl load naming an absolute script elsewhere: refused: {r.stderr.strip()}")
r = ctl("load", scenario(allowed, "hostname.xml", "/etc/hostname", "X"))
host = open("/etc/hostname").read().strip()
checks.check(r.returncode != 0 and "not a .py file" in r.stderr and (not host or host not in r.stderr.replace("/etc/hostname", "")),
             f"a script that is no .py file is refused unread: {r.stderr.strip()}")
os.symlink(os.path.join(outside, "marker.py"), os.path.join(allowed, "link.py"))
r = ctl("load", scenario(allowed, "link.xml", "link.py", "Marker"))
checks.check(r.returncode != 0 and not ran(outside), f"a link out of the allowed folder is refused: {r.stderr.strip()}")
r = ctl("load", scenario(allowed, "dots.xml", "../outside/marker.py", "Marker"))
checks.check(r.returncode != 0 and not ran(outside), f"'..' out of the allowed folder is refused: {r.stderr.strip()}")
r = ctl("set", "agents.controller.script", os.path.join(outside, "marker.py"))
checks.check(r.returncode != 0 and "names a script" in r.stderr and not ran(outside), f"ctl set of the script: refused: {r.stderr.strip()}")
p = ctl("parameters")
checks.check(p.returncode == 0 and "controller.script" not in p.stdout and "controller.class" in p.stdout,
             "ctl parameters (and so the web form) lists no script parameter")
sweep = os.path.join(tmp, "sweep.xml")
with open(sweep, "w") as f:
    f.write(f'<sweep name="s" scenario="{os.path.join(outside, "remote.xml")}" repetitions="1" database="{tmp}/s.sqlite">'
            '<axis path="run.seed"><value>1</value></axis></sweep>')
r = ctl("submit", sweep)
checks.check(r.returncode != 0 and not ran(outside), f"ctl submit of a sweep naming a script elsewhere: refused: {r.stderr.strip()}")
with open(sweep, "w") as f:
    f.write(f'<sweep name="s2" scenario="{session_scenario}" repetitions="1" database="{tmp}/s2.sqlite">'
            f'<axis path="agents.controller.script"><value>{os.path.join(outside, "marker.py")}</value></axis></sweep>')
r = ctl("submit", sweep)
checks.check(r.returncode != 0 and "never an axis" in r.stderr and not ran(outside), f"a sweep axis over the script: refused: {r.stderr.strip()}")
saved_file = os.path.join(tmp, "session-ck.xml")
s = ctl("save", saved_file)
saved = open(saved_file).read() if s.returncode == 0 else ""
with open(saved_file, "w") as f:
    f.write(saved.replace(f'scenario-directory="{allowed}"', f'scenario-directory="{outside}"'))
r = ctl("restore", saved_file)
checks.check(s.returncode == 0 and r.returncode != 0 and not ran(outside),
             f"ctl restore of a checkpoint pointed at another folder: refused: {s.stderr.strip()} {r.stderr.strip()}")
with open(saved_file, "w") as f:
    f.write(saved)
forget_run(allowed)
r = ctl("restore", saved_file)
checks.check(r.returncode == 0 and ran(allowed), f"ctl restore of the session's own checkpoint reads its script from the checkpoint's folder: {r.stderr.strip()}")
r = ctl("load", scenario(extra_dir, "extra.xml", "marker.py", "Marker"))
checks.check(r.returncode == 0 and ran(extra_dir), f"a folder named with --scripts is allowed: {r.stderr.strip()}")

# An endless control(): pause interrupts it; the explorer keeps serving.
r = ctl("load", scenario(allowed, "forever.xml", "forever.py", "Forever"))
stepping = subprocess.Popen([a.ves, "ctl", "step", "5"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
time.sleep(1)  # the step's frame has to be under way before pause is asked (nothing to wait on from outside)
t0 = time.monotonic()
pz = ctl("pause", timeout=30)
took = time.monotonic() - t0
out, err = stepping.communicate(timeout=30)
st = ctl("state")
checks.check(r.returncode == 0 and pz.returncode == 0 and took < 10 and stepping.returncode != 0 and "interrupted" in err,
             f"pause interrupts an endless control() ({took:.1f} s): {pz.stderr.strip()} / step: {err.strip()}")
checks.check(st.returncode == 0 and not process_gone(pids[1]), "the explorer answers after the interrupted frame")
again = ctl("step", "1")
checks.check(again.returncode != 0 and "load or reset" in again.stderr, f"the interrupted world steps no further: {again.stderr.strip()}")

# An endless control() whose step's client goes away: the frame is interrupted
# once it outlasts what a step's client waits (8 s), and the world answers again.
r = ctl("load", scenario(allowed, "forever2.xml", "forever.py", "Forever"))
stepping = subprocess.Popen([a.ves, "ctl", "step", "5"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
time.sleep(1)  # the step's frame has to be under way before its client goes (nothing to wait on from outside)
stepping.kill()
stepping.communicate(timeout=30)
t0 = time.monotonic()
answered = None
while time.monotonic() - t0 < 60:  # parameters waits for the world thread, and interrupts nothing
    if ctl("parameters", timeout=60).returncode == 0:
        answered = time.monotonic() - t0
        break
st = ctl("step", "1")
checks.check(r.returncode == 0 and answered is not None and "load or reset" in st.stderr and "longer than a step's client waits" in st.stderr,
             f"a step's client gone: its endless frame is interrupted and the world answers ({answered} s): {st.stderr.strip()}")
checks.check(not process_gone(pids[1]), "the explorer lives on after the abandoned step")

# os._exit and os.fork from a controller in a session: refused, the explorer lives.
ctl("load", scenario(allowed, "exit.xml", "process.py", "Process", 'call="exit"'))
r = ctl("step", "10")
checks.check(r.returncode != 0 and "os._exit()" in r.stderr and not process_gone(pids[1]),
             f"session: os._exit() in control() fails the frame, the explorer lives: {r.stderr.strip()}")
# A world that crashes the explorer (SIGSEGV through ctypes, which no guard
# stops): the explorer is restarted and given the world again once; after the
# second death it comes back without it, says why, and the session serves on.
r = ctl("load", scenario(allowed, "crash.xml", "process.py", "Process", 'call="crash"'))
r1 = ctl("step", "10", timeout=120)
r2 = ctl("step", "10", timeout=120)
checks.check(r.returncode == 0 and r1.returncode != 0 and r2.returncode != 0 and "was not loaded again" in r1.stderr + r2.stderr
             and "died 2 times" in r1.stderr + r2.stderr,
             f"a world that crashes the explorer twice is dropped, and the client told why: {r1.stderr.strip()} / {r2.stderr.strip()}")
checks.check(process_gone(pids[1]) and not process_gone(pids[0]), "the first explorer died; the conductor lives")
r3 = ctl("load", scenario(allowed, "prints2.xml", "prints.py", "Prints"))
r4 = ctl("step", "5", timeout=120)
checks.check(r3.returncode == 0 and r4.returncode == 0, f"the session serves a new world after the crashing one: {r3.stderr.strip()} {r4.stderr.strip()}")
ctl("load", scenario(allowed, "prints.xml", "prints.py", "Prints"))
r = ctl("step", "10")
checks.check(r.returncode == 0, f"session: a controller that prints steps (its output goes to stderr): {r.stderr.strip()}")
r = ctl("rate", "1e-12")
checks.check(r.returncode != 0 and "0.001" in r.stderr, f"ctl rate 1e-12 is refused: {r.stderr.strip()}")
ctl("shutdown")
checks.check(wait_gone(pids) == [], "session: shut down")
proc.wait(timeout=30)

# A sweep whose script never returns: the run fails at its run-timeout and the sweep ends.
forever = scenario(allowed, "forever-sweep.xml", "forever.py", "Forever")
with open(sweep, "w") as f:
    f.write(f'<sweep name="f" scenario="{forever}" repetitions="1" database="{tmp}/f.sqlite" run-timeout="3">'
            '<axis path="run.seed"><value>1</value><value>2</value></axis></sweep>')
t0 = time.monotonic()
r = run(a.ves, "sweep", sweep, "--units", "1", timeout=300)
took = time.monotonic() - t0
rows = []
try:
    rows = sqlite3.connect(f"{tmp}/f.sqlite").execute("SELECT failure FROM runs").fetchall()
except sqlite3.Error:
    pass
checks.check(len(rows) == 2 and all(f and "run-timeout" in f[0] for f in rows) and took < 120,
             f"runs past their run-timeout are failed with the reason, the sweep ends ({took:.0f} s): {rows} {r.stderr.strip()[-300:]}")

# ves run: a script cannot end, fork or kill the run, nor write its stdout.
for call in ("exit", "fork", "kill", "alarm"):
    trace = os.path.join(tmp, f"{call}.csv")
    r = run(a.ves, "run", scenario(allowed, f"{call}.xml", "process.py", "Process", f'call="{call}"'), "--trace", trace, timeout=120)
    frames = [l.split(",")[0] for l in open(trace).read().splitlines()[1:]] if os.path.exists(trace) else []
    checks.check(r.returncode == 1 and one_line(r) and "process.py:" in r.stderr and len(frames) == len(set(zip(frames, range(len(frames))))),
                 f"{call} from control(): the run ends in one line naming the script: {r.returncode} {r.stderr.strip()}")
r = run(a.ves, "run", scenario(allowed, "prints-run.xml", "prints.py", "Prints"), "--json", "--frames-max", "5")
try:
    parsed = json.loads(r.stdout)
except ValueError:
    parsed = None
checks.check(r.returncode == 0 and parsed is not None and "printed in frame" in r.stderr,
             f"print() goes to stderr; --json stays JSON: {r.stdout[:100]!r}")
for kind, words in (("string", "is str"), ("scalar", "shape ()"), ("shape", "shape (6,)"), ("missing", "gave no 'x'"),
                    ("setflags", "WRITEABLE"), ("resize", "resize"), ("complex", "complex")):
    r = run(a.ves, "run", scenario(allowed, f"m-{kind}.xml", "measures.py", "Measures", f'kind="{kind}"'), "--json", "--frames-max", "5")
    checks.check(r.returncode in (1, 2) and one_line(r) and "measures.py" in r.stderr and words in r.stderr,
                 f"measures.py {kind}: refused in one line: {r.returncode} {r.stderr.strip()[-300:]}")
code = f"""
import ves
try:
    ves.Simulation({scenario(allowed, 'py-exit.xml', 'process.py', 'Process', 'call="exit"')!r}).step(10)
    print("no error")
except ves.Error as e:
    print("ves.Error", e)
"""
r = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True, timeout=120,
                   env=with_preload(dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(a.ves), "..", "python"))))
checks.check("ves.Error" in r.stdout and "os._exit()" in r.stdout, f"the ves module raises ves.Error for a failed frame: {r.stdout.strip()} {r.stderr.strip()[-200:]}")

# Values past their range.
for sets, words in ((["agents.count=4294967297"], "count"), (["agents.count=0"], "count")):
    r = run(a.ves, "run", os.path.join(source, "xml/scenarios/diffusion-100.xml"), *sum((["--set", s] for s in sets), []))
    checks.check(r.returncode == 2 and one_line(r) and words in r.stderr, f"--set {sets}: refused: {r.stderr.strip()}")
fx = open(os.path.join(source, "xml/scenarios/foraging.xml")).read()
for attr, old in (('energy-per-item="4000000000000000000"', 'energy-per-item="1000"'),
                  ('energy-per-walking-robot="10000000000000000000"', 'energy-per-walking-robot="1"')):
    name = attr.split("=")[0]
    path = os.path.join(tmp, f"{name}.xml")
    with open(path, "w") as f:
        f.write(fx.replace(old, attr))
    r = run(a.ves, "run", path, "--frames-max", "5")
    checks.check(r.returncode == 2 and one_line(r) and name in r.stderr, f"{attr}: refused: {r.stderr.strip()}")

path = os.path.join(tmp, "rab-huge.xml")
with open(path, "w") as f:
    f.write(fx.replace('    <place region=', '    <sensor label="rab" plugin="range-and-bearing" max-packets="4096" message-size="1024"/>\n    <place region=', 1))
r = run(a.ves, "run", path, "--frames-max", "5")
checks.check(r.returncode == 2 and one_line(r) and "max-packets x message-size" in r.stderr, f"a 33 MB-a-robot message array: refused: {r.stderr.strip()}")
lights = "".join(f'  <light x="-2" y="{(i % 300) / 100 - 1.5}" z="1" intensity="3" colour="yellow"/>\n' for i in range(1001))
path = os.path.join(tmp, "lights.xml")
with open(path, "w") as f:
    f.write(fx.replace("  <agents ", lights + "  <agents ", 1))
r = run(a.ves, "run", path, "--frames-max", "5")
checks.check(r.returncode == 2 and one_line(r) and "at most 1000 lights" in r.stderr, f"1,001 lights: refused: {r.stderr.strip()}")
path = os.path.join(tmp, "items.xml")
with open(path, "w") as f:
    f.write(fx.replace('items="15"', 'items="1000000"'))
r = run(a.ves, "run", path, "--frames-max", "5")
checks.check(r.returncode == 2 and one_line(r) and "items" in r.stderr, f"a million food items: refused: {r.stderr.strip()}")

# Outputs: a user's CSV is not VES's series; two outputs never share a path.
users = os.path.join(tmp, "users.csv")
with open(users, "w") as f:
    f.write("frame,count\n1,2\n")
r = run(a.ves, "run", os.path.join(source, "xml/scenarios/diffusion-100.xml"), "--frames-max", "3", "--series", users)
checks.check(r.returncode == 2 and open(users).read() == "frame,count\n1,2\n", f"--series over a user's CSV: refused, the file kept: {r.stderr.strip()}")
same = os.path.join(tmp, "same.csv")
for pair in (("--series", "--trace"), ("--trace", "--placements")):
    r = run(a.ves, "run", os.path.join(source, "xml/scenarios/thesis-testcase.xml"), "--frames-max", "3", pair[0], same, pair[1], same)
    checks.check(r.returncode == 2 and one_line(r) and "give each its own" in r.stderr, f"{pair[0]} and {pair[1]} on one path: refused: {r.stderr.strip()}")
checks.done()
