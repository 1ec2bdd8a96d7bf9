"""VFF can hold an agent where it never stalls: a loaded agent jittering near
the site, or swinging to and fro on a line toward it (wider than trap-radius),
or one docking at the same block again and again while free blocks lying
against the structure cut every perimeter tour short. These runs, found by the
full thesis sweep and a search with the escapes off, never complete without
the builder's escape for each: with it each completes and builds the shape
correctly; with just that escape switched off (trap-frames=0 / dock-tries=0)
each reaches the frame limit, so the test exercises the escape and not luck.
They were found under the plugins' own rules (uniform start, slow zone at
blocks too, targets kept across trips), which the thesis case overrides with
the 2008 code's three; the runs are kept under those rules, set here."""
import concurrent.futures
import json
import os
import tempfile

from common import Checks, args, check_build_order, read_placements, read_shape, run

a = args()
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
shape = read_shape(os.path.join(a.source, "share/shapes/diamond-3.shape"))
checks = Checks("builder_traps")
tmp = tempfile.mkdtemp(prefix="ves-traps-")
PLUGIN_RULES = ["--set", "world.placement=uniform", "--set", "agents.controller.slow-zone=site-and-blocks",
                "--set", "agents.controller.slow-radius=3", "--set", "agents.sensor[block].target-rule=track",
                "--set", "agents.sensor[site].target-rule=track"]
# (agents, block-sensor range, seed, the escape that frees it)
cases = [(1, 48, 2855393171732734008, "trap-frames"), (1, 54, 1792796935943427684, "trap-frames"),
         (1, 30, 17, "trap-frames"), (1, 48, 5363461478919573378, "dock-tries")]


def both(case):
    agents, rng, seed, escape = case
    common = ["run", scenario, "--json", "--seed", str(seed), "--set", f"agents.count={agents}",
              "--set", f"agents.sensor[block].range={rng}", *PLUGIN_RULES]
    out = os.path.join(tmp, f"p-{seed}.csv")
    with_it = run(a.ves, *common, "--placements", out)
    without = run(a.ves, *common, "--set", f"agents.controller.{escape}=0", "--frames-max", "120000")
    return case, out, with_it, without


with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    for (agents, rng, seed, escape), out, r, r0 in pool.map(both, cases):
        tag = f"agents={agents} range={rng} seed={seed}"
        checks.check(r.returncode == 0, f"{tag}: completes with the {escape} escape: {r.stdout.strip()[:200]}")
        if r.returncode == 0:
            filled, problems = check_build_order(shape, read_placements(out))
            checks.check(filled == shape and not problems, f"{tag}: builds the shape: {problems[:3]}")
        j = json.loads(r0.stdout) if r0.stdout.strip() else {}
        checks.check(r0.returncode == 0 and not j.get("completed", True),
                     f"{tag}: stuck without it ({escape}=0: exit {r0.returncode}, {j.get('blocks_placed')} placed)")
checks.done()
