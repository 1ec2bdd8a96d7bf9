"""Agents {1, 4, 12, 24} x seeds 1..5 x block ranges {10, 40, 70}: every run of the
thesis case completes, builds exactly the shape, and an independent checker over
the placements CSV finds the structure connected after every placement and no
separation-rule violation."""
import concurrent.futures
import json
import os
import tempfile

from common import Checks, args, check_build_order, read_placements, read_shape, run

a = args()
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
shape = read_shape(os.path.join(a.source, "share/shapes/diamond-3.shape"))
checks = Checks("thesis_matrix")
tmp = tempfile.mkdtemp(prefix="ves-matrix-")


def one(agents, seed, rng):
    out = os.path.join(tmp, f"p-{agents}-{seed}-{rng}.csv")
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--set", f"agents.count={agents}",
            "--set", f"agents.sensor[block].range={rng}", "--frames-max", "200000", "--placements", out)
    return agents, seed, rng, r, out


jobs = [(n, s, rg) for rg in (10, 40, 70) for n in (1, 4, 12, 24) for s in range(1, 6)]
frames = {}
with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
    for agents, seed, rng, r, out in pool.map(lambda j: one(*j), jobs):
        tag = f"agents={agents} seed={seed} range={rng}"
        if r.returncode != 0:
            checks.check(False, f"{tag}: exit {r.returncode}: {r.stdout.strip()} {r.stderr.strip()}")
            continue
        j = json.loads(r.stdout)
        checks.check(j["completed"] and j["blocks_placed"] == 24, f"{tag}: completed")
        checks.check(j["agents"] == agents and sum(j["metrics_per_agent"]["blocks_placed"]) == 24, f"{tag}: per-agent counts")
        placements = read_placements(out)
        checks.check(len(placements) == 24 and placements[-1][0] == j["frames"], f"{tag}: last placement is the run's end")
        filled, problems = check_build_order(shape, placements)
        checks.check(filled == shape, f"{tag}: final structure equals the shape")
        checks.check(not problems, f"{tag}: {problems[:3]}")
        frames.setdefault(agents, []).append(j["frames"])
for n in sorted(frames):
    v = frames[n]
    print(f"agents {n:2d}: mean {sum(v) / len(v):8.0f} frames over {len(v)} runs")
# The thesis's finding: more agents finish sooner, steeply at first.
checks.check(sum(frames[1]) > sum(frames[4]) > sum(frames[12]) >= sum(frames[24]) * 0.8, "completion time falls with agents")
checks.done()
