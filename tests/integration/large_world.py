"""Worlds beyond the old 1,024-body broadphase: 1,100 agents and 600 blocks build
and step (Bullet's 16-bit handles), so do 20,000 bodies (its 32-bit sweep and
prune); a world past VES's limit is refused before it is built, with one line."""
import json
import os

from common import Checks, args, run

a = args()
checks = Checks("large_world")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")

for agents, blocks, side in [(1100, 600, 201), (14000, 6000, 801)]:
    # The 2008 grid holds a few hundred starts within 20.5 ft of the seed; the uniform placement grows with the arena.
    r = run(a.ves, "run", scenario, "--set", "world.placement=uniform", "--set", f"agents.count={agents}", "--set", f"blocks.count={blocks}",
            "--set", f"world.arena-width={side}", "--set", f"world.arena-depth={side}", "--frames-max", "3", "--json",
            timeout=600)
    out = json.loads(r.stdout) if r.returncode in (0, 1) and r.stdout.strip() else {}
    checks.check(r.returncode == 0 and out.get("frames") == 3 and out.get("agents") == agents,
                 f"{agents} agents + {blocks} blocks ({agents + blocks + 6} bodies) build and step 3 frames: "
                 f"{r.returncode} {r.stdout[:200]} {r.stderr[:300]}")

r = run(a.ves, "run", scenario, "--set", "agents.count=999999", "--set", "blocks.count=999999",
        "--set", "world.arena-width=4000", "--set", "world.arena-depth=4000", "--set", "world.grid-cell=8")
lines = r.stderr.strip().splitlines()
checks.check(r.returncode == 2 and len(lines) == 1 and "VES supports at most 1000000" in lines[0],
             f"too many bodies: refused in one line: {r.returncode} {lines}")
checks.done()
