"""The block kinds on the swarm-sized diamond (841 cells): every kind at 1, 4, 12
and 24 agents x seeds 1-5 completes, and the independent checker finds every
placement connected and no separation-rule gap. Hours on two cores (inert with
24 agents: about 6 minutes a run, 400,000 frames),
so it runs only with VES_LONG_TESTS=1 (skipped otherwise, exit 77)."""
import concurrent.futures
import json
import os
import sys
import tempfile

from common import Checks, args, check_build_order, read_placements, run, shape_from_rows

if os.environ.get("VES_LONG_TESTS") != "1":
    print("block_kinds_large: skipped (set VES_LONG_TESTS=1 to run it)")
    sys.exit(77)
a = args()
checks = Checks("block_kinds_large")
tmp = tempfile.mkdtemp(prefix="ves-kinds-large-")
scenario = os.path.join(a.source, "xml/scenarios/kinds-diamond-20.xml")
rows = [l.rstrip() for l in open(os.path.join(a.source, "share/shapes/diamond-20.shape")) if l.strip() and not l.startswith(";")]
shape = shape_from_rows(rows, seed=(0, 20))


def one(kind, agents, seed):
    out = os.path.join(tmp, f"p-{kind}-{agents}-{seed}.csv")
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--threads", "1", "--set", f"structure.plugin={kind}",
            "--set", f"agents.count={agents}", "--placements", out, timeout=3600)
    return kind, agents, seed, r, out


jobs = [(k, n, s) for k in ("inert", "labelled", "relabelable", "communicating-blocks") for n in (24, 12, 4, 1) for s in range(1, 6)]
with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
    for kind, agents, seed, r, out in pool.map(lambda j: one(*j), jobs):
        tag = f"{kind} agents={agents} seed={seed}"
        if r.returncode != 0:
            checks.check(False, f"{tag}: exit {r.returncode}: {r.stdout.strip()[-300:]} {r.stderr.strip()}")
            continue
        j = json.loads(r.stdout)
        checks.check(j["completed"], f"{tag}: completed ({j.get('reason', '')})")
        filled, problems = check_build_order(shape, read_placements(out))
        checks.check(filled == shape and not problems, f"{tag}: the whole shape, no violation: {problems[:3]}")
        print(f"{tag}: {j['frames']} frames, {j['wall_seconds']:.0f} s", flush=True)
checks.done()
