"""Agent groups: several <agents> in one world, each its own controller,
sensors, actuators, body and start. Two groups of builders with different
block-sensor ranges and a mix of builders and diffusion robots run, with
per-group results; <place> regions and <pose> lists are honoured; bad groups
are refused in one line naming the file, line and column (or the --set);
group parameter paths work in --set and sweeps; the world's measures reach
--json, the results database and `ves report --metric`."""
import json
import os
import re
import shutil
import sqlite3
import tempfile

from common import Checks, args, run

a = args()
checks = Checks("agent_groups")
tmp = tempfile.mkdtemp(prefix="ves-groups-")
scenarios = os.path.join(a.source, "xml/scenarios")
mixed = os.path.join(scenarios, "thesis-mixed.xml")
wanderers = os.path.join(scenarios, "construction-wanderers.xml")
out = lambda name: os.path.join(tmp, name)


def run_json(*argv):
    r = run(a.ves, "run", *argv, "--json")
    checks.check(r.returncode == 0, f"ves run {' '.join(argv)}: {r.stderr.strip()[-300:]}")
    try:
        return json.loads(r.stdout)
    except ValueError:
        return {}


def trace_rows(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line in f:
            rows.append(dict(zip(header, line.strip().split(","))))
    return header, rows


# Two groups of builders: per-group counts and blocks add up to the run's.
j = run_json(mixed)
groups = j.get("groups", [])
checks.check([(g["name"], g["agents"]) for g in groups] == [("far", 12), ("near", 12)], f"two groups of 12: {groups}")
checks.check(j.get("completed") and j["metrics"]["blocks_placed"] == 24, f"the mixed swarm completes the diamond: {j.get('metrics')}")
per_agent = j.get("metrics_per_agent", {}).get("blocks_placed", [])
checks.check(len(per_agent) == 24 and [g["metrics"]["blocks_placed"] for g in groups] == [sum(per_agent[:12]), sum(per_agent[12:])],
             f"each group's blocks are its agents' blocks: {[g['metrics'] for g in groups]} vs {per_agent}")
checks.check(j.get("time_to_completion") == j.get("frames"), "time to completion is the world's measure, the run's frames")
# A group's own parameters: the near group's range set to the far group's makes the swarm homogeneous again.
far_only = run_json(mixed, "--set", "agents[near].sensor[block].range=70")
checks.check(far_only.get("frames") != j.get("frames"), "agents[near].sensor[block].range changes the run")
r = run(a.ves, "run", mixed, "--set", "agents.count=4")
checks.check(r.returncode == 2 and "there are 2 <agents> elements: name one, agents[far], agents[near]" in r.stderr
             and len(r.stderr.strip().splitlines()) == 1, f"agents.count with two groups names them: {r.stderr.strip()}")
r = run(a.ves, "run", mixed, "--set", "agents[mid].count=4")
checks.check(r.returncode == 2 and "--set agents[mid].count=4" in r.stderr and "agents[far], agents[near]" in r.stderr,
             f"an unknown group in --set: {r.stderr.strip()}")

# Builders and wanderers: two control schemes, the wanderers start in their region and place no block.
trace = out("wanderers.csv")
j = run_json(wanderers, "--trace", trace, "--trace-every", "1", "--frames-max", "1")
header, rows = trace_rows(trace)
checks.check(header == ["frame", "agent", "x", "y", "mode", "holding", "turning", "heading"],
             f"the world's and the wanderers' controller's traced measures: {header}")
checks.check(all(r["turning"] == "" for r in rows if int(r["agent"]) < 12) and all(r["turning"] in ("0", "1") for r in rows if int(r["agent"]) >= 12),
             "a builder has no value of the wanderers' measure")
starts = [r for r in rows if r["frame"] == "1"]
wander = [r for r in starts if int(r["agent"]) >= 12]
checks.check(len(wander) == 6 and all(-24 <= float(r["x"]) <= -2 and -24 <= float(r["y"]) <= -2 for r in wander),
             f"the wanderers start inside <place region='-24 -24 -2 -2'>: {[(r['x'], r['y']) for r in wander]}")
checks.check(all(r["mode"] in ("straight", "turn") for r in wander) and all(r["mode"] not in ("straight", "turn") for r in starts[:12]),
             "each group runs its own controller")
j = run_json(wanderers)
checks.check(j.get("completed") and j["groups"][1]["metrics"]["blocks_placed"] == 0 and j["groups"][0]["metrics"]["blocks_placed"] == 24,
             f"the builders build, the wanderers do not: {j.get('groups')}")
moved = run_json(wanderers, "--frames-max", "600", "--trace", out("w600.csv"), "--trace-every", "600")
_, later = trace_rows(out("w600.csv"))
checks.check(any(float(r["x"]) > -2 or float(r["y"]) > -2 for r in later if int(r["agent"]) >= 12),
             "the wanderers leave their region: they wander")

# Poses: each agent where it is told, facing as told.
with open(wanderers) as f:
    text = f.read()
poses = "".join(f'<pose x="{x}" y="-20" heading="90"/>' for x in (-20, -15, -10))
posed = out("posed.xml")
with open(posed, "w") as f:
    f.write(text.replace('count="6" size="1" mass="2" shape="cylinder"', 'count="3" size="1" mass="2" shape="cylinder"')
            .replace('<place region="-24 -24 -2 -2"/>', poses))
run_json(posed, "--trace", out("posed.csv"), "--frames-max", "1")
_, rows = trace_rows(out("posed.csv"))
got = [(round(float(r["x"])), round(float(r["y"])), round(float(r["heading"]), 1)) for r in rows if int(r["agent"]) >= 12]
checks.check(got == [(-20, -20, 1.6), (-15, -20, 1.6), (-10, -20, 1.6)], f"<pose> places and turns each agent: {got}")

# Bad groups: one line each, with file:line:col.
def refused(name, document, pattern):
    path = out(name)
    with open(path, "w") as f:
        f.write(document)
    r = run(a.ves, "run", path)
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2 and len(lines) == 1 and re.search(pattern, lines[0]) is not None,
                 f"{name}: refused in one line matching {pattern!r}: {r.stderr.strip()}")


with open(mixed) as f:
    mixed_text = f.read()
refused("duplicate.xml", mixed_text.replace('name="near"', 'name="far"'),
        r"duplicate\.xml:\d+:\d+: duplicate group name 'far' \(first at line \d+\)")
refused("unnamed.xml", mixed_text.replace(' name="near"', ''), r"unnamed\.xml:\d+:\d+: <agents> needs a name: this scenario has 2 groups")
refused("poses.xml", text.replace('<place region="-24 -24 -2 -2"/>', '<pose x="-20" y="-20"/><pose x="-15" y="-20"/>'),
        r"poses\.xml:\d+:\d+: group 'wanderers' has 2 <pose> elements for 6 agents")
refused("region.xml", text.replace('region="-24 -24 -2 -2"', 'region="-24 -24 -30 -2"'), r"region\.xml:\d+:\d+: <place region> must have x1 > x0")
refused("outside.xml", text.replace('region="-24 -24 -2 -2"', 'region="-24 -24 -2 90"'), r"outside\.xml:\d+:\d+: <place region> reaches outside the world")

# Checkpoints cover groups, actuators with their noise, and round bodies: a
# run restored half-way goes on exactly as the uninterrupted one.
def restored_equals_whole(name, scenario, *sets):
    argv = [scenario, "--frames-max", "1200", *[x for s in sets for x in ("--set", s)]]
    whole, rest, ck = out(f"{name}-whole.csv"), out(f"{name}-rest.csv"), out(f"{name}-ck")
    r1 = run(a.ves, "run", *argv, "--trace", whole, "--trace-every", "50")
    r2 = run(a.ves, "run", *argv, "--checkpoint-every", "400", "--checkpoint", ck)
    r3 = run(a.ves, "run", "--restore", os.path.join(ck, "checkpoint-000000400.xml"), "--trace", rest, "--trace-every", "50")
    ok = all(r.returncode == 0 for r in (r1, r2, r3))
    tail = lambda p: [l for l in open(p).read().splitlines()[1:] if int(l.split(",")[0]) > 400] if os.path.exists(p) else []
    checks.check(ok and tail(whole) and tail(whole) == tail(rest),
                 f"{name}: restored at frame 400, the same courses to frame 1200: {(r1.stderr + r2.stderr + r3.stderr).strip()[-300:]}")


restored_equals_whole("wanderers", wanderers)
restored_equals_whole("diffusion", os.path.join(scenarios, "diffusion-100.xml"), "agents.actuator[wheels].noise=0.005")

# Faults of a world's own come from its schema fragment and are checked by it.
with open(os.path.join(scenarios, "diffusion-100.xml")) as f:
    diffusion_text = f.read()
refused("diffusion-faults.xml", diffusion_text.replace("</agents>", '</agents><faults message-loss="0.1"/>'),
        r"diffusion-faults\.xml:\d+:\d+: <faults message-loss> is not a fault of world 'diffusion'")
with open(os.path.join(scenarios, "kinds-faults.xml")) as f:
    kinds_text = f.read()
refused("loss.xml", kinds_text.replace('message-loss="0"', 'message-loss="2"'), r"loss\.xml:\d+:\d+: .*message-loss")
r = run(a.ves, "run", os.path.join(scenarios, "kinds-faults.xml"), "--set", "faults.message-loss=0.2", "--json")
checks.check(r.returncode == 0 and json.loads(r.stdout).get("completed") is not None, f"the construction world's message-loss still runs: {r.stderr[-200:]}")

# A sweep over one group's count, into a database with the world's measures, reported by any of them.
sweep = out("wanderers-sweep.xml")
with open(os.path.join(a.source, "xml/sweeps/wanderers.xml")) as f:
    sweep_text = f.read()
with open(sweep, "w") as f:
    f.write(sweep_text.replace('scenario="../scenarios/construction-wanderers.xml"', f'scenario="{wanderers}"')
            .replace('repetitions="10"', 'repetitions="2"').replace('database="wanderers.sqlite"', f'database="{out("w.sqlite")}"'))
r = run(a.ves, "sweep", sweep, "--units", "2")
checks.check(r.returncode == 0, f"the wanderers sweep runs: {r.stderr.strip()[-400:]}")
db = sqlite3.connect(out("w.sqlite"))
names = [n for (n,) in db.execute("SELECT DISTINCT name FROM metrics ORDER BY position")]
checks.check(names == ["time_to_completion", "blocks_placed", "blocks_total", "holding", "turning"],
             f"the database holds the world's measures, then the controllers': {names}")
per_group = db.execute("SELECT COUNT(*) FROM metrics WHERE grp = 'wanderers' AND name = 'blocks_placed' AND value = 0").fetchone()[0]
checks.check(per_group == 10, f"and each group's values (10 runs, the wanderers placing none): {per_group}")
db.close()
report = out("report")
r = run(a.ves, "report", out("w.sqlite"), "--out", report, "--metric", "blocks_placed", "--group", "builders", "--format", "svg")
table = open(os.path.join(report, "table.csv")).read() if os.path.exists(os.path.join(report, "table.csv")) else ""
checks.check(r.returncode == 0 and "blocks_placed" in table and ",24," in table, f"ves report --metric blocks_placed --group builders: {r.stderr.strip()[-300:]} {table[:300]}")
r = run(a.ves, "report", out("w.sqlite"), "--out", out("report2"), "--metric", "food")
checks.check(r.returncode == 2 and "no measure 'food'" in r.stderr and "time_to_completion" in r.stderr, f"an unknown measure: {r.stderr.strip()}")

shutil.rmtree(tmp, ignore_errors=True)
checks.done()
