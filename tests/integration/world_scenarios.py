"""Scenarios of other worlds: the diffusion world (ARGoS's foot-bot diffusion)
and the 10,000-builder construction swarm run to their frame limit; world
parts are checked strictly, each error naming the file, line and column.
VES_FULL_SCALE=1 runs diffusion-10k and swarm-10k to their own frame limits
(minutes); by default they run a few frames."""
import json
import os
import re
import tempfile

from common import Checks, args, run

a = args()
scenarios = os.path.join(a.source, "xml/scenarios")
checks = Checks("world_scenarios")
tmp = tempfile.mkdtemp(prefix="ves-worlds-")
full = os.environ.get("VES_FULL_SCALE") == "1"


def ran(name, frames=None):
    cmd = [a.ves, "run", os.path.join(scenarios, name), "--json"]
    if frames:
        cmd += ["--frames-max", str(frames)]
    r = run(*cmd, timeout=3600)
    try:
        return r, json.loads(r.stdout)
    except ValueError:
        return r, {}


for name, agents, limit in (("diffusion-100.xml", 100, 1000), ("diffusion-1k.xml", 1000, 1000),
                            ("diffusion-10k.xml", 10000, None if full else 30)):
    r, j = ran(name, limit if limit != 1000 else None)
    frames = limit or 1000
    checks.check(r.returncode == 0, f"{name}: a world without a goal ends well at its frame limit (exit {r.returncode}: {r.stderr.strip()})")
    checks.check(j.get("frames") == frames and j.get("agents") == agents and j.get("completed") is True,
                 f"{name}: {agents} robots ran {frames} frames ({j})")

# Robots move, and turn: a trace of diffusion-100 shows both.
trace = os.path.join(tmp, "d100.csv")
r = run(a.ves, "run", os.path.join(scenarios, "diffusion-100.xml"), "--frames-max", "300", "--trace", trace, "--trace-every", "100")
rows = [l.split(",") for l in open(trace).read().splitlines()[1:]] if r.returncode == 0 else []
first = {row[1]: (float(row[2]), float(row[3])) for row in rows if row[0] == "100"}
last = {row[1]: (float(row[2]), float(row[3])) for row in rows if row[0] == "300"}
moved = sum(1 for k in first if k in last and abs(first[k][0] - last[k][0]) + abs(first[k][1] - last[k][1]) > 0.2)
turning = sum(1 for row in rows if row[4] == "turn")
checks.check(moved > 50, f"diffusion-100: most robots moved over 20 s ({moved} of {len(first)})")
checks.check(turning > 0, f"diffusion-100: some robots were turning away from something ({turning} rows)")

r, j = ran("swarm-10k.xml", None if full else 10)
checks.check(r.returncode in (0, 1) and j.get("agents") == 10000 and j.get("frames") == (2000 if full else 10),
             f"swarm-10k: 10,000 builders ran to the frame limit ({r.returncode}: {r.stderr.strip()[:200]})")

# ves bench scale --json: one figure per world, count and thread setting.
r = run(a.ves, "bench", "scale", "--worlds", "diffusion,construction", "--agents", "60", "--frames", "5",
        "--repetitions", "1", "--json", timeout=600)
try:
    figures = json.loads(r.stdout)
except ValueError:
    figures = []
kinds = {(f.get("world"), f.get("agents"), f.get("threads")) for f in figures}
checks.check(r.returncode == 0 and len(figures) >= 2 and {w for w, _, _ in kinds} == {"diffusion", "construction"} and
             all(f["agent_steps_per_second"] > 0 and f["peak_rss_mib"] > 1 and f["frames"] == 5 for f in figures),
             f"bench scale --json gives a positive figure and peak memory per case ({r.stderr.strip()[:200]})")
many = [f for f in figures if f.get("threads", 1) > 1]
checks.check(all(f.get("times_one_thread", 0) > 0 for f in many),
             "bench scale --json gives each multi-thread case its ratio to one thread measured beside it")

# Strict world parts.
def variant(base, old, new, fname):
    text = open(os.path.join(scenarios, base)).read()
    assert old in text, old
    path = os.path.join(tmp, fname)
    with open(path, "w") as f:
        f.write(text.replace(old, new, 1))
    return path


def refused(path, pattern, what):
    for command in ("run", "validate"):
        r = run(a.ves, command, path)
        line = r.stderr.strip()
        checks.check(r.returncode == 2 and re.search(pattern, line) and line.count("\n") == 0,
                     f"{what} ({command}): {line}")


cases = [
    (variant("diffusion-100.xml", "  <agents", "  <blocks count=\"3\"/>\n  <agents", "d-blocks.xml"),
     r"d-blocks\.xml:\d+:\d+: <blocks> is not part of world 'diffusion'", "a construction element in a diffusion scenario"),
    (variant("thesis-testcase.xml", "  <shape file=\"diamond-3.shape\"/>\n", "", "no-shape.xml"),
     r"no-shape\.xml:\d+:\d+: the construction world needs a <shape> element", "a construction scenario without <shape>"),
    (variant("thesis-testcase.xml", "  <shape file", "  <blocks count=\"5\"/>\n  <shape file", "two-blocks.xml"),
     r"two-blocks\.xml:18:\d+: a second <blocks>", "two <blocks>"),
    (variant("thesis-testcase.xml", "  <shape file", "  <gizmo size=\"2\"/>\n  <shape file", "gizmo.xml"),
     r"gizmo\.xml:18:\d+: .*gizmo", "an element no world declares"),
    (variant("thesis-testcase.xml", "<blocks count=\"24\"", "<blocks count=\"-4\"", "negative.xml"),
     r"negative\.xml:17:\d+: attribute 'count' of <blocks>", "a construction attribute out of its range (the fragment's schema)"),
    (variant("diffusion-100.xml", "boxes=\"10\"", "boxes=\"-1\"", "d-boxes.xml"),
     r"d-boxes\.xml:\d+:\d+: .*boxes", "a diffusion parameter out of range"),
    (variant("diffusion-100.xml", "arena-width=\"10.119\" arena-depth=\"10.119\"", "arena-width=\"1\" arena-depth=\"1\"", "d-crowded.xml"),
     r"d-crowded\.xml:\d+:\d+: cannot place .* too crowded", "a diffusion arena too small for its robots"),
]
for path, pattern, what in cases:
    refused(path, pattern, what)
checks.done()
