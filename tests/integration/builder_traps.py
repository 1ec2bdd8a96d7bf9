"""VFF can hold a loaded agent in a local minimum near the site: jittering among
free blocks, or leaving build mode at a free block and starting it again in the
same spot, for ever, without ever stalling. These runs, found by the full thesis
sweep, never completed before the builder's trap escape (trap-frames /
trap-radius): with it each completes and builds the shape correctly; with it
switched off (trap-frames=0) each still reaches the frame limit, so the test
exercises the escape and not luck."""
import json
import os
import tempfile

from common import Checks, args, check_build_order, read_placements, read_shape, run

a = args()
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
shape = read_shape(os.path.join(a.source, "share/shapes/diamond-3.shape"))
checks = Checks("builder_traps")
tmp = tempfile.mkdtemp(prefix="ves-traps-")
# (agents, block-sensor range, seed) from the sweep's database
cases = [(1, 20, 251327681956411580), (1, 44, 6405624636289690915), (1, 68, 83412864472676941),
         (2, 48, 1854149698758333027)]
for agents, rng, seed in cases:
    tag = f"agents={agents} range={rng} seed={seed}"
    common = ["run", scenario, "--json", "--seed", str(seed), "--set", f"agents.count={agents}",
              "--set", f"agents.sensor[block].range={rng}"]
    out = os.path.join(tmp, f"p-{seed}.csv")
    r = run(a.ves, *common, "--placements", out)
    checks.check(r.returncode == 0, f"{tag}: completes with the trap escape: {r.stdout.strip()[:200]}")
    if r.returncode == 0:
        filled, problems = check_build_order(shape, read_placements(out))
        checks.check(filled == shape and not problems, f"{tag}: builds the shape: {problems[:3]}")
    r = run(a.ves, *common, "--set", "agents.controller.trap-frames=0")
    j = json.loads(r.stdout) if r.stdout.strip() else {}
    checks.check(r.returncode == 1 and not j.get("completed", True), f"{tag}: stuck without it (exit {r.returncode})")
checks.done()
