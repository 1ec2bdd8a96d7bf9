"""Controllers written in Python (plugin `python`): the example diffusion class
drives diffusion-100's robots exactly as the C++ `diffusion` controller does
(traces byte for byte over 5 seeds, so their measures agree well within 2 %);
the same bytes on 1 and 2 threads and across runs; a checkpoint restores a
Python-controlled run to the same end (and a class without save() is refused
by name); a <vary> gives part of a group its own instance; every script error
is refused in one line naming the script's file and line (exit 2 at load,
1 during the run); a session whose script raises keeps serving; the `ves`
module and a sweep on units run such a scenario."""
import json
import os
import sqlite3
import subprocess
import tempfile

from common import Checks, args, free_port_base, process_gone, run, start_session, wait_gone, with_preload

a = args()
a.ves = os.path.abspath(a.ves)
checks = Checks("python_controllers")
tmp = tempfile.mkdtemp(prefix="ves-python-")
examples = os.path.join(os.path.abspath(a.source), "share/examples/python-controllers")
python_diffusion = os.path.join(examples, "diffusion-100.xml")
cpp_diffusion = os.path.join(os.path.abspath(a.source), "xml/scenarios/diffusion-100.xml")
out = lambda name: os.path.join(tmp, name)


def traced(scenario, name, *argv):
    r = run(a.ves, "run", scenario, "--trace", out(name), "--trace-columns", "", "--json", *argv)
    checks.check(r.returncode == 0, f"ves run {os.path.basename(scenario)} {' '.join(argv)}: {r.stderr.strip()[-300:]}")
    try:
        return open(out(name)).read(), json.loads(r.stdout)
    except (OSError, ValueError):
        return "", {}


# 1. The same behaviour as the C++ controller: identical courses, so equal measures.
sums = {"py": {"mean_displacement": 0.0, "turning": 0.0}, "cc": {"mean_displacement": 0.0, "turning": 0.0}}
for seed in range(1, 6):
    py_trace, py = traced(python_diffusion, f"py{seed}.csv", "--seed", str(seed))
    cc_trace, cc = traced(cpp_diffusion, f"cc{seed}.csv", "--seed", str(seed))
    checks.check(py_trace and py_trace == cc_trace, f"seed {seed}: the Python controller's trace is the C++ controller's, byte for byte")
    for side, j in (("py", py), ("cc", cc)):
        for m in sums[side]:
            sums[side][m] += j.get("metrics", {}).get(m, float("nan"))
for m in ("mean_displacement", "turning"):
    p, c = sums["py"][m] / 5, sums["cc"][m] / 5
    checks.check(c > 0 and abs(p - c) <= 0.02 * c, f"{m} at 100 s, mean of 5 seeds: Python {p}, C++ {c} (within 2 %)")
checks.check(py.get("frames") == 1000 and "turning" in py.get("metrics_per_agent", {}),
             f"the class's declared measure reaches --json per agent: {sorted(py.get('metrics_per_agent', {}))}")
modes = {line.split(",")[4] for line in py_trace.splitlines()[1:]}
checks.check(modes == {"straight", "turn"}, f"the class's modes name the agents' modes in the trace: {modes}")

# The README's twenty lines (NumPy's arctan2 and mean, not the C++ order of
# sums): the same behaviour within a few per cent over the same 5 seeds.
readme = open(os.path.join(a.source, "README.md")).read()
section = readme[readme.index("## Controllers in Python"):]
code = section[section.index("```python") + len("```python"):section.index("```", section.index("```python") + 9)]
script_path = out("readme_diffusion.py")
with open(script_path, "w") as f:
    f.write(code)
text = open(python_diffusion).read().replace('script="diffusion.py"', f'script="{script_path}"')
with open(out("readme.xml"), "w") as f:
    f.write(text)
moved, turning = 0.0, 0.0
for seed in range(1, 6):
    trace, j = traced(out("readme.xml"), f"readme{seed}.csv", "--seed", str(seed))
    moved += j.get("metrics", {}).get("mean_displacement", float("nan")) / 5
    last = [l.split(",") for l in trace.splitlines()[1:] if l.startswith("1000,")]
    turning += sum(r[4] == "turn" for r in last) / max(1, len(last)) / 5
c_moved, c_turning = sums["cc"]["mean_displacement"] / 5, sums["cc"]["turning"] / 5
checks.check(abs(moved - c_moved) <= 0.05 * c_moved and abs(turning - c_turning) <= 0.05,
             f"the README's controller: mean displacement {moved} (C++ {c_moved}), turning {turning} (C++ {c_turning}) at 100 s over 5 seeds")

# 2. Same bytes for 1 and 2 threads, and twice.
one, _ = traced(python_diffusion, "t1.csv", "--threads", "1")
two, _ = traced(python_diffusion, "t2.csv", "--threads", "2")
again, _ = traced(python_diffusion, "t2b.csv", "--threads", "2")
checks.check(one and one == two == again, "Python-controlled runs: the same bytes on 1 and 2 threads and across runs")

# 3. Checkpoints: restored at 400, the same courses to the end.
whole = out("whole.csv")
r1 = run(a.ves, "run", python_diffusion, "--trace", whole, "--trace-every", "50")
ck = out("ck")
r2 = run(a.ves, "run", python_diffusion, "--checkpoint-every", "400", "--checkpoint", ck)
rest = out("rest.csv")
r3 = run(a.ves, "run", "--restore", os.path.join(ck, "checkpoint-000000400.xml"), "--trace", rest, "--trace-every", "50")
ok = r1.returncode == r2.returncode == r3.returncode == 0
after = lambda path: [l for l in open(path) if l[0].isdigit() and int(l.split(",")[0]) > 400] if ok else []
checks.check(ok and after(whole) and after(whole) == after(rest),
             f"a Python-controlled run restored at frame 400 goes on as the whole run: {(r1.stderr + r2.stderr + r3.stderr).strip()[-300:]}")
checks.check(ok and 'of="group"' in open(os.path.join(ck, "checkpoint-000000400.xml")).read(),
             "the checkpoint holds the group controller's state once")


def scenario_with(script, klass, name, extra="", agents_extra=""):
    text = open(python_diffusion).read().replace('script="diffusion.py" class="Diffusion"', f'script="{script}" class="{klass}"{extra}')
    text = text.replace('</agents>', agents_extra + '</agents>')
    path = out(name + ".xml")
    with open(path, "w") as f:
        f.write(text)
    return path


def script(name, body):
    with open(out(name), "w") as f:
        f.write(body)
    return name


stateless = script("stateless.py", """
class Still:
    def __init__(self, group):
        pass
    def control(self, frame, sensors, actuators, modes):
        actuators["wheels"][:] = 0.02
""")
r = run(a.ves, "run", scenario_with(stateless, "Still", "stateless"), "--checkpoint-every", "10", "--checkpoint", out("ck2"))
checks.check(r.returncode != 0 and "class 'Still'" in r.stderr and "save()" in r.stderr and len(r.stderr.strip().splitlines()) == 1
             and "the agents' controller cannot" in r.stderr,
             f"a class without save() cannot be checkpointed, said in one line: {r.returncode} {r.stderr.strip()}")

# 4. <vary>: agents 0-49 get their own instance with their own parameters.
params = script("params.py", """
class Speed:
    modes = ("slow", "fast")
    def __init__(self, group):
        self.v = float(group.params["velocity"])
        self.size = group.size
        wheels = group.actuators["wheels"]
        assert wheels.shape == (2,) and wheels.unit == "world units/s" and "wheel" in wheels.docs["wheels"], vars(wheels)
        ring = group.sensors["proximity"]
        assert ring.fields == {"readings": (24,)} and ring.angles.shape == (24,) and ring.directions.shape == (24, 2)
        assert group.sensors["position"].fields == {"position": (2,), "heading": (), "velocity": (2,)}
    def control(self, frame, sensors, actuators, modes):
        actuators["wheels"][:] = self.v
        modes[:] = 1 if self.v > 0.04 else 0
""")
varied = scenario_with(params, "Speed", "varied", "",
                       '  <vary first="0" last="49" path="controller.velocity" value="0.03"/>\n  ')
trace, j = traced(varied, "varied.csv", "--frames-max", "20")
rows = [l.split(",") for l in trace.splitlines()[1:] if l.startswith("20,")]
slow = {int(r[1]) for r in rows if r[4] == "slow"}
checks.check(slow == set(range(50)) and len(rows) == 100, f"<vary> on a python controller: agents 0-49 slow, the rest fast: {sorted(slow)[:5]}..")

# 5. Errors: one line naming the script's file and line; exit 2 at load, 1 during the run.
cases = [
    ("missing", "absent.py", "C", 2, ["script 'absent.py' not found"]),
    ("syntax", script("syntax.py", "class C:\n    def control(self, frame, sensors, actuators, modes)\n        pass\n"), "C", 2,
     ["syntax.py:2:", "SyntaxError"]),
    ("no class", script("noclass.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n        pass\n"), "D", 2,
     ["noclass.py", "no class 'D'", "C"]),
    ("no control", script("nocontrol.py", "import numpy\n\nclass C:\n    pass\n"), "C", 2, ["nocontrol.py:3:", "no control("]),
    ("wrong control", script("badargs.py", "class C:\n    def control(self, frame):\n        pass\n"), "C", 2, ["badargs.py:2:", "must take"]),
    ("init raises", script("init.py", "class C:\n    def __init__(self, group):\n        self.s = group.sensors['sonar']\n"
                                      "    def control(self, frame, sensors, actuators, modes):\n        pass\n"), "C", 2,
     ["init.py:3:", "KeyError", "sonar"]),
    ("control raises", script("raise.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                          "        if frame == 5:\n            raise ValueError('bad things')\n"), "C", 1,
     ["raise.py:4:", "ValueError: bad things", "frame 5"]),
    ("wrong shape", script("shape.py", "import numpy as np\nclass C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                       "        actuators['wheels'] = np.zeros((3, 2))\n"), "C", 1,
     ["shape.py:3:", "(3, 2)", "(100, 2)"]),
    ("NaN command", script("nan.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                     "        actuators['wheels'][:] = 0.01\n        if frame == 7:\n"
                                     "            actuators['wheels'][4, 1] = float('nan')\n"), "C", 1,
     ["nan.py:2:", "NaN", "agent 4", "frame 7"]),
    ("bad mode", script("mode.py", "class C:\n    modes = ('a', 'b')\n    def control(self, frame, sensors, actuators, modes):\n"
                                   "        modes[:] = 2\n"), "C", 1, ["mode.py:3:", "modes[0] is 2"]),
    ("resized", script("resize.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                    "        actuators['wheels'].resize((5, 2), refcheck=False)\n"), "C", 1,
     ["resize.py:3:", "cannot resize this array", "frame 1"]),
    ("modes resized", script("resizemodes.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                               "        modes.resize((3,), refcheck=False)\n"), "C", 1,
     ["resizemodes.py:3:", "cannot resize this array"]),
    ("sensors written", script("readonly.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                              "        sensors['proximity'][0, 0] = 1\n"), "C", 1,
     ["readonly.py:3:", "ValueError", "read-only"]),
]
for what, name, klass, code, words in cases:
    path = scenario_with(name, klass, "err-" + what.replace(" ", "-"))
    r = run(a.ves, "run", path)
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == code and len(lines) == 1 and all(w in lines[0] for w in words),
                 f"{what}: exit {code}, one line with {words}: {r.returncode} {lines}")

# The construction world's example: a random-search builder through the gripper's arrays.
builder = os.path.join(examples, "random-builder.xml")
placed = []
for t in ("1", "2"):
    r = run(a.ves, "run", builder, "--frames-max", "20000", "--threads", t, "--placements", out(f"rb{t}.csv"), "--json")
    try:
        placed.append((json.loads(r.stdout)["metrics"]["blocks_placed"], open(out(f"rb{t}.csv")).read()))
    except (ValueError, KeyError, OSError):
        checks.check(False, f"random builder on {t} thread(s): {r.stderr.strip()[-300:]}")
if len(placed) == 2:
    checks.check(placed[0][0] >= 3 and placed[0][1].count("\n") == placed[0][0] + 1,
                 f"the Python random builder picks blocks up and attaches them with the gripper: {placed[0][0]} placed in 20,000 frames")
    checks.check(placed[0] == placed[1], "the random builder's placements: the same bytes on 1 and 2 threads")
bad_pick = script("badpick.py", "class C:\n    def control(self, frame, sensors, actuators, modes):\n"
                                "        actuators['gripper'].pick[:] = 1e9\n")
text = open(builder).read().replace('script="random_builder.py"', f'script="{bad_pick}"')
with open(out("badpick.xml"), "w") as f:
    f.write(text)
r = run(a.ves, "run", out("badpick.xml"))
checks.check(r.returncode == 1 and "badpick.py:2:" in r.stderr and "pick names entity" in r.stderr and "(frame 1)" in r.stderr,
             f"a pick-up of an entity that does not exist: exit 1 naming the script: {r.returncode} {r.stderr.strip()}")

# The foraging world's example: every foraging device through arrays.
forager = os.path.join(examples, "foraging.xml")
got = []
for t in ("1", "2"):
    r = run(a.ves, "run", forager, "--frames-max", "2000", "--threads", t, "--json", "--trace", out(f"fo{t}.csv"))
    try:
        got.append((json.loads(r.stdout)["metrics"], open(out(f"fo{t}.csv")).read()))
    except (ValueError, KeyError, OSError):
        checks.check(False, f"Python forager on {t} thread(s): {r.stderr.strip()[-300:]}")
if len(got) == 2:
    checks.check(got[0][0].get("food_collected", 0) > 0, f"the Python forager brings food to the nest: {got[0][0]}")
    checks.check(got[0] == got[1], "the Python forager: the same bytes on 1 and 2 threads")

# 6. A session whose script raises: the step is refused, the explorer lives, a reset runs again.
env = dict(os.environ)
env.pop("DISPLAY", None)
base = free_port_base(3)
env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{base}/Conductor"
raising = scenario_with("raise.py", "C", "session-raise")
proc, info = start_session(a.ves, raising, env, base, extra=("--scripts", examples))
pids = [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]
ctl = lambda *argv: subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=60, env=env)
s = ctl("step", "10")
checks.check(s.returncode == 2 and "raise.py:4:" in s.stderr and "ValueError" in s.stderr,
             f"session: the failing frame's step is refused naming the script: {s.returncode} {s.stderr.strip()}")
checks.check(not process_gone(pids[1]), "session: the explorer keeps serving after the script raised")
again = ctl("step", "1")
checks.check(again.returncode == 2 and "load or reset" in again.stderr, f"session: a stopped world steps no further: {again.stderr.strip()}")
state = ctl("state")
checks.check(state.returncode == 0 and 'frame="5"' in state.stdout, "session: the stopped world can still be looked at (frame 5)")
ctl("reset")
s = ctl("step", "3")
checks.check(s.returncode == 0 and not process_gone(pids[1]), f"session: after reset it runs again: {s.stderr.strip()}")
load = ctl("load", python_diffusion)
s = ctl("step", "20")
checks.check(load.returncode == 0 and s.returncode == 0 and "20" in s.stdout, f"session: a Python-controlled world loads and steps: {s.stdout} {s.stderr}")
ctl("shutdown")
checks.check(wait_gone(pids) == [], "session: shut down")
proc.wait(timeout=30)

# 7. The ves module: a Simulation of a Python-controlled scenario.
code = f"""
import numpy as np, ves
p = ves.Simulation({python_diffusion!r}); p.step(200)
c = ves.Simulation({cpp_diffusion!r}); c.step(200)
print(p.frame, bool((p.poses == c.poses).all()), p.modes[0] in ("straight", "turn"))
"""
env_py = with_preload(dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(a.ves), "..", "python")))
env_py.pop("DISPLAY", None)
r = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True, timeout=300, env=env_py)
checks.check(r.returncode == 0 and r.stdout.split() == ["200", "True", "True"],
             f"ves.Simulation of a Python-controlled scenario: the C++ controller's poses at frame 200: {r.stdout} {r.stderr[-300:]}")

# 8. A sweep on units over a parameter of the class.
sweep = out("sweep.xml")
with open(sweep, "w") as f:
    f.write(f"""<?xml version="1.0" encoding="UTF-8"?>
<sweep name="python-speeds" scenario="{python_diffusion}" repetitions="2" base-seed="1" database="{out('sweep.sqlite')}">
  <axis path="agents.controller.velocity"><value>0.03</value><value>0.05</value></axis>
</sweep>
""")
r = run(a.ves, "sweep", sweep, "--units", "2", "--set", "run.frames-max=300")
rows = []
try:
    db = sqlite3.connect(out("sweep.sqlite"))
    rows = db.execute("select run, value from metrics where name='mean_displacement' and (grp is null or grp = '') order by run").fetchall()
except sqlite3.Error as e:
    print(e)
checks.check(r.returncode == 0 and len(rows) == 4, f"a sweep of a Python-controlled scenario on 2 units: 4 runs measured: {rows} {r.stderr.strip()[-300:]}")
if len(rows) == 4:
    checks.check(rows[0][1] != rows[2][1] or rows[1][1] != rows[3][1], f"the class's parameter reaches it from the sweep's axis: {rows}")
checks.done()
