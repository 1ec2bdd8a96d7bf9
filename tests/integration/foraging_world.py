"""The foraging world, built from plugins alone: each sensor's readings
against cases worked out by hand here (a light at a known distance and angle,
the floor under each ground sensor, a message's range and bearing, a body in
the way, ARGoS's proximity curve); food picked up and dropped, a new item
placed, the energy to the unit; the shipped example runs, the same bytes on 1
and 2 threads, and a checkpoint restores it to the same end. The readings are
taken through a Python controller that writes its group's arrays to a file."""
import json
import math
import os
import subprocess
import tempfile

from common import Checks, args, run, with_preload

a = args()
a.ves = os.path.abspath(a.ves)
checks = Checks("foraging_world")
tmp = tempfile.mkdtemp(prefix="ves-foraging-")
out = lambda name: os.path.join(tmp, name)
foraging = os.path.join(os.path.abspath(a.source), "xml/scenarios/foraging.xml")

# A controller that drives with fixed wheel speeds, sends a fixed message and
# writes every sensor array at the frames asked for.
with open(out("probe.py"), "w") as f:
    f.write('''
import json
import numpy as np

class Probe:
    def __init__(self, group):
        self.out = group.params["out"]
        self.at = [int(x) for x in group.params.get("at", "1").split()]
        self.wheels = [float(x) for x in group.params.get("wheels", "0 0").split()]
        self.drive_until = int(group.params.get("drive-until", "1000000"))
        self.then = [float(x) for x in group.params.get("then", "0 0").split()]
        self.stop_at = int(group.params.get("stop-at", "1000000"))
        self.seen = {}

    def control(self, frame, sensors, actuators, modes):
        if frame in self.at:
            snap = {}
            for label, dev in sensors.items():
                if isinstance(dev, np.ndarray):
                    snap[label] = dev.tolist()
                else:
                    snap[label] = {k: v.tolist() for k, v in vars(dev).items()}
            self.seen[frame] = snap
            with open(self.out, "w") as f:
                json.dump(self.seen, f)
        actuators["wheels"][:] = self.wheels if frame <= self.drive_until else self.then if frame <= self.stop_at else [0.0, 0.0]
        actuators["rab"][:] = 0
        actuators["rab"][:, 0] = np.arange(1, len(actuators["rab"]) + 1)  # each robot says its number
''')


def scenario(name, poses, lights="", food='<food items="0" region="1.5 1.5 1.6 1.6"/>', nest='<nest region="-9.95 -9.95 -8 9.95"/>',
             size=20, probe_params="", frames=3, extra_agents=""):
    text = f'''<?xml version="1.0" encoding="UTF-8"?>
<scenario name="{name}">
  <run seed="1" timestep="0.1" frames-max="{frames}"/>
  <world plugin="foraging" arena-width="{size - 0.1}" arena-depth="{size - 0.1}"/>
  {nest}
  {food}
  {lights}
  <agents count="{len(poses)}" size="0.17" mass="1.6">
    <controller plugin="python" script="{out('probe.py')}" out="{out(name + '.json')}" {probe_params}/>
    {extra_agents}
    {''.join(f'<pose x="{x}" y="{y}" heading="{h}"/>' for x, y, h in poses)}
  </agents>
</scenario>
'''
    path = out(name + ".xml")
    with open(path, "w") as f:
        f.write(text)
    return path


def probe(name, *argv, **kw):
    path = scenario(name, **kw)
    r = run(a.ves, "run", path, "--json", *argv)
    checks.check(r.returncode == 0, f"{name}: {r.stderr.strip()[-400:]}")
    try:
        return json.load(open(out(name + ".json"))), json.loads(r.stdout)
    except (OSError, ValueError):
        return {}, {}


near = lambda x, y, tol=1e-9: abs(x - y) <= tol
first = lambda got, frame, label: (got.get(frame, {}).get(label) or [[]])[0]  # robot 0's row


def signed(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


# Light: ARGoS's rot_z_only model, worked out here from its text.
def light_readings(robot, heading_deg, lights):
    angles = [signed(math.pi / 24 + k * math.pi / 12) for k in range(24)]
    r = [0.0] * 24
    yaw = math.radians(heading_deg)
    for lx, ly, lz, intensity in lights:
        v = ((lx - robot[0]) / intensity, (ly - robot[1]) / intensity, lz / intensity)
        d = math.sqrt(sum(c * c for c in v))
        value = 0.0 if d > 2.5 else math.exp(-2 * d)
        angle = math.atan2(v[1], v[0]) - yaw
        for k in range(24):  # every sensor within 90 degrees of the light: the 13 ARGoS visits
            apart = abs(signed(angle - angles[k]))
            if apart <= math.pi / 2:
                r[k] += value * (1 - 2 * apart / math.pi)
    return [min(1.0, max(0.0, x)) for x in r]


for heading in (0, 90, 33):
    lights = [(1.0, 0.5, 1.0, 2.0)]
    got, _ = probe(f"light{heading}", poses=[(0, 0, heading)], lights='<light x="1" y="0.5" z="1" intensity="2"/>')
    reading = first(got, "1", "light")
    want = light_readings((0, 0), heading, lights)
    checks.check(len(reading) == 24 and all(near(x, y) for x, y in zip(reading, want)),
                 f"light at (1, 0.5, 1), intensity 2, robot heading {heading}: {reading[:4]}.. against {want[:4]}..")
checks.check(max(want) > 0.2 and sum(1 for x in want if x > 0) == 12, f"the light lights half the ring: {want}")
got, _ = probe("light-far", poses=[(0, 0, 0)], lights='<light x="6" y="0" z="1" intensity="2"/>')
checks.check(first(got, "1", "light") == [0.0] * 24, "a light 3.04 (scaled) away reads 0 everywhere (beyond 2.5)")
two, _ = probe("light-two", poses=[(0, 0, 0)], lights='<light x="1" y="0" z="0.5" intensity="1"/><light x="-1" y="0" z="0.5" intensity="1"/>')
want = light_readings((0, 0), 0, [(1, 0, 0.5, 1), (-1, 0, 0.5, 1)])
checks.check(all(near(x, y) for x, y in zip(first(two, "1", "light"), want)), "two lights add up")
# A body across the line from the robot's bottom point to the light shades it,
# as ARGoS's occlusion check: the line rises 1 m over the 1 m to the light, so
# a foot-bot (0.1469 m tall, radius 0.085) whose edge it meets lower than that
# blocks it. Centre 0.2 m towards the light: met 0.115 m out, at 0.115 m high
# (below its top); centre 0.3 m: met at 0.215 m high (above); beside the line: not met.
lit = light_readings((0, 0), 0, [(1.0, 0.0, 1.0, 2.0)])
for name, other, shaded in (("shade-near", (0.2, 0.0), True), ("shade-far", (0.3, 0.0), False), ("shade-beside", (0.2, 0.3), False)):
    got, _ = probe(name, poses=[(0, 0, 0), (*other, 0)], lights='<light x="1" y="0" z="1" intensity="2"/>')
    reading = first(got, "1", "light")
    want = [0.0] * 24 if shaded else lit
    checks.check(len(reading) == 24 and all(near(x, y) for x, y in zip(reading, want)),
                 f"a robot at {other}, light at (1, 0, 1): {'shaded, reads 0' if shaded else 'lit as with nothing between'}: {reading[:3]}..")

# Ground: grey in the nest, white outside, black on a food item; four points turning with the body.
ground_at = lambda got: first(got, "1", "ground")
got, _ = probe("ground-edge", poses=[(-7.99 + 0.05, 0, 0)], nest='<nest region="-9.95 -9.95 -7.99 9.95"/>')
grey = 128 / 255
g = ground_at(got)
# Facing +x at x = -7.94: the front sensors (x + 0.063) are outside the nest, the back ones (x - 0.063) in it.
checks.check(len(g) == 4 and near(g[0], 1) and near(g[3], 1) and near(g[1], grey) and near(g[2], grey),
             f"ground at the nest's edge, facing out: front white, back grey: {g}")
got, _ = probe("ground-turned", poses=[(-7.99 + 0.05, 0, 180)], nest='<nest region="-9.95 -9.95 -7.99 9.95"/>')
g = ground_at(got)
checks.check(len(g) == 4 and near(g[0], grey) and near(g[3], grey) and near(g[1], 1) and near(g[2], 1),
             f"turned round: front grey, back white: {g}")
# One food item at (2, 2) (its region a point); the robot's front-left sensor over it.
got, j = probe("ground-food", poses=[(2 - 0.063, 2 - 0.0116 - 0.12, 0)], food='<food items="1" radius="0.1" region="2 2 2 2"/>')
g = ground_at(got)
# front left (0.063, 0.0116) lands at (2, 1.88): 0.12 from the item, outside its radius; move closer below.
checks.check(len(g) == 4 and all(near(x, 1) for x in g), f"0.12 m from the item: all white: {g}")
got, j = probe("ground-food2", poses=[(2 - 0.063, 2 - 0.0116 - 0.05, 0)], food='<food items="1" radius="0.1" region="2 2 2 2"/>')
g = ground_at(got)
# front left at (2, 1.95): 0.05 from it (black); front right (0.063, -0.0116) at (2, 1.9268): 0.073 (black);
# the back ones at x = 1.874: 0.135 and 0.143 away (white).
checks.check(len(g) == 4 and near(g[0], 0) and near(g[3], 0) and near(g[1], 1) and near(g[2], 1), f"over the item's edge: front black, back white: {g}")

# Range and bearing: messages from last frame, range in cm, bearing in the body frame, line of sight.
got, _ = probe("rab", poses=[(0, 0, 0), (1, 0, 90), (0, -2, 45)], probe_params='at="2"')
rab = got.get("2", {}).get("rab", {})
heard = rab.get("heard", [])
checks.check(heard == [2, 2, 2], f"each of three robots in range hears the other two: {heard}")
if heard == [2, 2, 2]:
    # Robot 0 hears 1 (100 cm, bearing 0) and 2 (300 cm, bearing -90 deg), in robot order.
    checks.check(near(rab["range"][0][0], 100, 1e-4) and near(rab["bearing"][0][0], 0, 1e-6) and rab["data"][0][0][0] == 2,
                 f"robot 0 hears robot 1 at 100 cm, bearing 0, saying 2: {rab['range'][0][:2]} {rab['bearing'][0][:2]}")
    checks.check(near(rab["range"][0][1], 200, 1e-4) and near(rab["bearing"][0][1], -math.pi / 2, 1e-6) and rab["data"][0][1][0] == 3,
                 "robot 0 hears robot 2 at 200 cm, bearing -90 degrees")
    # Robot 1, facing +y, hears robot 0 at (-1, 0): in its frame straight to the left (+90 degrees).
    checks.check(near(rab["bearing"][1][0], math.pi / 2, 1e-6) and rab["data"][1][0][0] == 1, f"robot 1 (facing +y) hears robot 0 at +90 degrees: {rab['bearing'][1][:2]}")
    # Robot 2 at (0, -2) facing 45 deg hears robot 0 at (0, 2) from it: bearing 45 deg; robot 1 at (1, 2): atan2(2, 1) - 45 deg.
    checks.check(near(rab["bearing"][2][0], math.pi / 4, 1e-6) and near(rab["bearing"][2][1], math.atan2(2, 1) - math.pi / 4, 1e-6)
                 and near(rab["range"][2][1], 100 * math.sqrt(5), 1e-4), f"robot 2 hears both at their bearings: {rab['bearing'][2][:2]}")
got, _ = probe("rab-blocked", poses=[(0, 0, 0), (1, 0, 0), (0.5, 0, 0)], probe_params='at="2"')
heard = got.get("2", {}).get("rab", {}).get("heard", [])
checks.check(heard == [1, 1, 2], f"a robot between two blocks their messages (each end hears only the middle one, robot 2): {heard}")
# At most max-packets messages, the nearest in sight: five robots round robot 0
# at 0.5, 0.8, .. 1.7 m, a sixth at 1 m hidden behind the nearest.
ring = [(0, 0, 0)] + [(r * math.cos(math.radians(72 * k)), r * math.sin(math.radians(72 * k)), 0) for k, r in enumerate((0.5, 0.8, 1.1, 1.4, 1.7))]
got, _ = probe("rab-nearest", poses=ring + [(1.0, 0, 0)], probe_params='at="2"',
               extra_agents='<sensor label="rab" plugin="range-and-bearing" max-packets="3"/>')
rab = got.get("2", {}).get("rab", {})
checks.check(rab.get("heard", [None])[0] == 3 and [row[0] for row in rab.get("data", [[]])[0]] == [2, 3, 4]
             and all(near(x, y, 1e-4) for x, y in zip(rab.get("range", [[]])[0], (50, 80, 110))),
             f"max-packets 3: robot 0 hears the three nearest in sight (robots 1, 2, 3; robot 6 at 1 m is hidden): {rab}")
# ARGoS's foot-bot rab_range: 3 m (footbot_entity.cpp).
got, _ = probe("rab-range", poses=[(0, 0, 0), (3.05, 0, 0), (0, 2.95, 0)], probe_params='at="2"')
checks.check(got.get("2", {}).get("rab", {}).get("heard", []) == [1, 0, 1],
             f"3.05 m apart: out of the 3 m range; 2.95 m: in it: {got.get('2', {}).get('rab', {}).get('heard')}")
got, _ = probe("rab-first", poses=[(0, 0, 0), (1, 0, 0)], probe_params='at="1"')
checks.check(got.get("1", {}).get("rab", {}).get("heard", []) == [0, 0], "nothing is heard in frame 1: messages arrive the frame after they are sent")

# Proximity with ARGoS's curve: a ray straight at a wall 0.05 m from the body's edge.
half = 10 - 0.05  # the arena's inner half-width
got, _ = probe("proximity", poses=[(half - 0.085 - 0.05, 0, -7.5)])
p = first(got, "1", "proximity")
want = 0.0100527 / (0.05 + 0.000163)
checks.check(len(p) == 24 and near(p[0], want, 1e-6), f"proximity (response argos): ray 0 at a wall 0.05 m away reads 0.0100527/(0.05+0.000163) = {want}: {p[:2]}")
got, _ = probe("proximity-touch", poses=[(half - 0.085 - 0.005, 0, -7.5)])
p = first(got, "1", "proximity")
checks.check(len(p) == 24 and p[0] == 1.0, f"proximity: 5 mm from the wall reads 1 (below 0.0099 m): {p[:2]}")

# Food: picked up on an item outside the nest, dropped in it, a new item, energy to the unit.
# The only item sits at (0.4, 0) (its region a point); the robot starts on it, backs west
# at 0.1 m/s into the nest (x < 0.3) for 30 frames, then drives east for 30:
# back at the item's place, it finds the new item placed there when it dropped the first.
food = '<food items="1" radius="0.1" region="0.4 0 0.4 0" energy-per-item="1000" energy-per-walking-robot="3"/>'
nest = '<nest region="-9.95 -9.95 0.3 9.95"/>'
got, j = probe("food", poses=[(0.4, 0, 0)], food=food, nest=nest, frames=40,
               probe_params='at="1 2 20 40" wheels="-0.1 -0.1" drive-until="30"')
item = lambda f: (got.get(str(f), {}).get("item") or [None])[0]
checks.check(item(1) == 0 and item(2) == 1 and item(40) == 0, f"picked up after frame 1, dropped in the nest by frame 40: {item(1)} {item(2)} {item(40)}")
m = j.get("metrics", {})
checks.check(m.get("food_collected") == 1 and m.get("energy") == 1000 - 3 * 30 and m.get("walking") == 0 and m.get("resting") == 1,
             f"one item collected; energy 1000 - 3 x 30 walking frames = 910: {m}")
again, j2 = probe("food-again", poses=[(0.4, 0, 0)], food=food, nest=nest, frames=90,
                  probe_params='at="40 90" wheels="-0.1 -0.1" drive-until="30" then="0.1 0.1" stop-at="60"')
back = lambda f: (again.get(str(f), {}).get("item") or [None])[0]
m2 = j2.get("metrics", {})
checks.check(back(40) == 0 and back(90) == 1 and m2.get("food_collected") == 1 and m2.get("energy") == 1000 - 3 * 60,
             f"a new item was placed (where the only spot is): picked up again on the way back; energy 1000 - 3 x 60: {back(40)} {back(90)} {m2}")
g40 = first(got, "40", "ground")
checks.check(len(g40) == 4 and all(near(x, 128 / 255) for x in g40), f"the robot stands in the nest (grey under all four): {g40}")
r = run(a.ves, "run", out("food.xml"), "--set", "run.frames-max=60", "--snapshot", out("food.png"))
checks.check(r.returncode == 0 and os.path.getsize(out("food.png")) > 1000, "a picture of the food world")

# The shipped example: runs, counts add up, 1 and 2 threads the same, checkpoints restore.
r = run(a.ves, "run", foraging, "--json", "--frames-max", "3000")
try:
    j = json.loads(r.stdout)
except ValueError:
    j = {}
m = j.get("metrics", {})
checks.check(r.returncode == 0 and m.get("walking", -1) + m.get("resting", -1) == 20 and m.get("food_collected", 0) > 0
             and m.get("food_collected") == sum(j.get("metrics_per_agent", {}).get("items_delivered", [])),
             f"foraging.xml for 300 s: food collected, every robot walking or resting: {m}")
# The loop functions' figures a frame (--series): energy changes by exactly
# 1000 an item collected less one a walking robot, every frame of the example.
r = run(a.ves, "run", foraging, "--frames-max", "2000", "--series", out("series.csv"))
rows = [l.strip().split(",") for l in open(out("series.csv"))] if r.returncode == 0 else [[]]
head = rows[0]
checks.check(head[:5] == ["frame", "food_collected", "energy", "walking", "resting"] and len(rows) == 2001,
             f"--series: frame and each measure's run value, every frame: {head} {len(rows)} {r.stderr.strip()[-200:]}")
if len(rows) == 2001:
    col = {name: k for k, name in enumerate(head)}
    value = lambda row, name: float(row[col[name]])
    wrong = [int(value(b, "frame")) for a_, b in zip(rows[1:], rows[2:])
             if value(b, "energy") - value(a_, "energy") != 1000 * (value(b, "food_collected") - value(a_, "food_collected")) - value(b, "walking")
             or value(b, "walking") + value(b, "resting") != 20]
    checks.check(not wrong and value(rows[-1], "food_collected") > 0,
                 f"every frame: energy += 1000 x items collected - walking robots, walking + resting = 20 (wrong at {wrong[:5]})")
for t in ("1", "2"):
    run(a.ves, "run", foraging, "--frames-max", "1500", "--threads", t, "--trace", out(f"t{t}.csv"))
checks.check(open(out("t1.csv")).read() == open(out("t2.csv")).read(), "foraging: the same trace on 1 and 2 threads")
ck = out("ck")
r1 = run(a.ves, "run", foraging, "--frames-max", "1500", "--trace", out("whole.csv"), "--trace-every", "10", "--json")
r2 = run(a.ves, "run", foraging, "--frames-max", "1500", "--checkpoint-every", "600", "--checkpoint", ck)
r3 = run(a.ves, "run", "--restore", os.path.join(ck, "checkpoint-000000600.xml"), "--trace", out("rest.csv"), "--trace-every", "10", "--json")
after = lambda p: [l for l in open(p) if l[0].isdigit() and int(l.split(",")[0]) > 600]
ok = r1.returncode == r2.returncode == r3.returncode == 0
same_end = ok and json.loads(r1.stdout)["metrics"] == json.loads(r3.stdout)["metrics"]
checks.check(ok and after(out("whole.csv")) == after(out("rest.csv")) and same_end,
             f"foraging restored at frame 600: the same courses and figures at 1500: {(r1.stderr + r2.stderr + r3.stderr).strip()[-300:]}")
# A sweep on units, reported by a measure of the world's; the ves module; a session.
sweep = out("sweep.xml")
with open(sweep, "w") as f:
    f.write(f"""<?xml version="1.0" encoding="UTF-8"?>
<sweep name="foraging-small" scenario="{foraging}" repetitions="2" base-seed="1" database="{out('sweep.sqlite')}">
  <axis path="agents.count"><value>5</value><value>10</value></axis>
</sweep>
""")
r = run(a.ves, "sweep", sweep, "--units", "2", "--set", "run.frames-max=1000")
rep = run(a.ves, "report", out("sweep.sqlite"), "--metric", "energy", "--out", out("report"))
table = open(out("report/table.md")).read() if os.path.exists(out("report/table.md")) else ""
checks.check(r.returncode == 0 and rep.returncode == 0 and "| agents.count | energy |" in table and "| 10 |" in table,
             f"a foraging sweep on 2 units, reported by energy: {rep.stderr.strip()[-300:]} {table[:200]}")
code = f"""
import ves
s = ves.Simulation({foraging!r}, seed=3)
s.step(1000)
m = s.state()["metrics"]
print(s.frame, m["walking"] + m["resting"], m["food_collected"] >= 0)
"""
env = with_preload(dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(a.ves), "..", "python")))
env.pop("DISPLAY", None)
r = subprocess.run(["/usr/bin/python3", "-c", code], capture_output=True, text=True, timeout=300, env=env)
checks.check(r.returncode == 0 and r.stdout.split() == ["1000", "20", "True"], f"ves.Simulation of foraging.xml: {r.stdout} {r.stderr[-300:]}")
# Friction as ARGoS's dynamics2d sets it (foot-bot bodies 0.7, fixed boxes 0.1;
# two touching bodies get the product, in chipmunk as in Bullet): robot on
# robot 0.49, robot on wall 0.07.
r = run(a.ves, "plugins")
block = r.stdout[r.stdout.find("ARGoS's foot-bot foraging world"):]
default = lambda name: next((float(l.split("default ")[1].split(",")[0].split()[0]) for l in block.splitlines()
                             if l.strip().startswith(name + " (")), None)
fr, wf = default("friction"), default("wall-friction")
checks.check(fr is not None and wf is not None and near(fr * fr, 0.49, 1e-12) and near(fr * wf, 0.07, 1e-12),
             f"the foraging world's frictions give ARGoS's robot-robot 0.49 and robot-wall 0.07: {fr} {wf}")
# ves bench costs runs each case at n and 2n (its figures are for the note; here: it runs and says each).
r = run(a.ves, "bench", "costs", "--robots", "40", "--frames", "2")
rows = [l for l in r.stdout.splitlines() if "ms" in l and " x" in l]
checks.check(r.returncode == 0 and len(rows) == 7, f"ves bench costs prints its seven figures: {r.stdout[-600:]} {r.stderr.strip()[-300:]}")

from common import free_port_base, start_session, wait_gone
base = free_port_base(3)
env = dict(os.environ, VES_CONDUCTOR=f"corbaloc::127.0.0.1:{base}/Conductor")
env.pop("DISPLAY", None)
proc, info = start_session(a.ves, foraging, env, base)
pids = [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]
ctl = lambda *argv: subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=60, env=env)
s = ctl("step", "100")
state = ctl("state")
checks.check(s.returncode == 0 and 'name="food_collected"' in state.stdout and 'frame="100"' in state.stdout,
             f"a session runs the foraging world and reports its measures: {s.stderr.strip()} {state.stdout[:200]}")
ctl("shutdown")
checks.check(wait_gone(pids) == [], "session shut down")
proc.wait(timeout=30)
checks.done()
