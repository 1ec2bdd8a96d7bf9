#!/usr/bin/env python3
"""Issue 12's behaviour: one agent with a 10 ft block sensor completes (the
builder's wander breaks the orbit that held it under the plugins' own rules;
without the wander those seeds circle for ever, while the thesis case's 2008
rules never enter that orbit); <vary> gives some agents other parameters and is
refused clearly when wrong; a legacy-range sweep gives, at its first range,
exactly the runs of a scenario whose older agents keep the kept range, and
elsewhere the same runs as the plain sweep."""
import concurrent.futures
import json
import os
import subprocess
import tempfile

from common import Checks, args, run, sweep_rows

a = args()
checks = Checks("fidelity")
tmp = tempfile.mkdtemp(prefix="ves-fidelity-")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
env = dict(os.environ)
env.pop("DISPLAY", None)


def one_agent(seed, *extra):
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--set", "agents.count=1",
            "--set", "agents.sensor[block].range=10", *extra)
    return seed, r


# Under the plugins' own rules (uniform start, slow zone at blocks too, targets
# kept across trips) seeds 2, 7 and 9 orbited for ever before the wander
# (found over seeds 1..20; share/doc/fidelity.md); 14 is an ordinary run. The
# thesis case's 2008 rules finish all 20 even without the wander.
PLUGIN_DEFAULTS = ["--set", "world.placement=uniform", "--set", "agents.controller.slow-zone=site-and-blocks",
                   "--set", "agents.controller.slow-radius=3", "--set", "agents.sensor[block].target-rule=track",
                   "--set", "agents.sensor[site].target-rule=track"]
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    for seed, r in pool.map(lambda s: one_agent(s, *PLUGIN_DEFAULTS), (2, 7, 9, 14)):
        j = json.loads(r.stdout) if r.returncode == 0 else {}
        checks.check(j.get("completed") and j.get("blocks_placed") == 24,
                     f"one agent at 10 ft, the plugins' rules, seed {seed}: completes ({r.returncode} {r.stdout.strip()[:160]})")
    seed, r = one_agent(2, *PLUGIN_DEFAULTS, "--set", "agents.controller.search-frames=0", "--frames-max", "150000")
    j = json.loads(r.stdout) if r.stdout.strip() else {}
    checks.check(r.returncode == 0 and not j.get("completed", True) and j.get("blocks_placed") == 23,
                 f"seed 2 without the wander circles with 23 of 24 blocks placed: {r.returncode} {r.stdout.strip()[:160]}")
    for seed, r in pool.map(lambda s: one_agent(s, "--set", "agents.controller.search-frames=0"), (2, 7, 9)):
        j = json.loads(r.stdout) if r.returncode == 0 else {}
        checks.check(j.get("completed") and j.get("blocks_placed") == 24,
                     f"the thesis case's 2008 rules, seed {seed}, no wander: completes ({r.returncode} {r.stdout.strip()[:160]})")

# The two vff modes are both there and differ.
outs = {}
for mode in ("2008", "thesis-text"):
    r = run(a.ves, "run", scenario, "--json", "--seed", "3", "--set", "agents.count=4", "--set", f"agents.avoidance.mode={mode}")
    outs[mode] = json.loads(r.stdout)["frames"] if r.returncode == 0 else None
checks.check(None not in outs.values() and outs["2008"] != outs["thesis-text"], f"vff modes run and differ: {outs}")
r = run(a.ves, "run", scenario, "--set", "agents.avoidance.mode=2009")
checks.check(r.returncode == 2 and "mode must be '2008' or 'thesis-text'" in r.stderr, f"a bad mode is refused: {r.stderr}")


def with_vary(vary, count=3, rng=10):
    text = open(scenario).read()
    text = text.replace('<agents count="24"', f'<agents count="{count}"')
    text = text.replace('range="70" rate', f'range="{rng}" rate')
    text = text.replace("  </agents>", f"    {vary}\n  </agents>")
    path = os.path.join(tmp, f"vary-{abs(hash(vary))}.xml")
    open(path, "w").write(text)
    return path


plain = run(a.ves, "run", with_vary(""), "--json", "--seed", "11", "--placements", os.path.join(tmp, "plain.csv"))
varied_path = with_vary('<vary first="0" last="1" path="sensor[block].range" value="70"/>')
varied = run(a.ves, "run", varied_path, "--json", "--seed", "11", "--placements", os.path.join(tmp, "varied.csv"))
checks.check(plain.returncode == 0 and varied.returncode == 0, f"runs with and without <vary>: {plain.stderr} {varied.stderr}")
checks.check(open(os.path.join(tmp, "plain.csv")).read() != open(os.path.join(tmp, "varied.csv")).read(),
             "two agents at 70 ft build differently from all at 10 ft")
same = run(a.ves, "run", with_vary('<vary first="0" last="2" path="sensor[block].range" value="10"/>'), "--json", "--seed",
           "11", "--placements", os.path.join(tmp, "same.csv"))
checks.check(same.returncode == 0 and open(os.path.join(tmp, "same.csv")).read() == open(os.path.join(tmp, "plain.csv")).read(),
             "a <vary> to the value every agent has changes nothing")
for vary, words in [('<vary first="2" last="3" path="sensor[block].range" value="70"/>', "agent 3 does not exist"),
                    ('<vary first="0" path="sensor[eyes].range" value="70"/>', "no sensor labelled 'eyes'"),
                    ('<vary first="0" path="sensor[block].range" value="far"/>', "range"),
                    ('<vary first="2" last="1" path="controller.speed" value="3"/>', "last (1) is before first (2)"),
                    ('<vary first="0" path="sensor[block].plugin" value="hold"/>', "path must be"),
                    ('<vary first="0" path="body.speed" value="3"/>', "path"),
                    ('<vary first="0" last="99999999999999" path="controller.speed" value="3"/>', "beyond any agent count")]:
    r = run(a.ves, "validate", with_vary(vary))
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2 and len(lines) == 1 and words in lines[0] and ".xml:" in lines[0],
                 f"{vary}: refused in one line with file:line ({r.returncode} {lines})")

# A legacy-range sweep against its plain twin and against explicit <vary>.
def write_sweep(name, extra):
    path = os.path.join(tmp, name + ".xml")
    open(path, "w").write(f'<?xml version="1.0"?>\n<sweep name="{name}" scenario="{scenario}" repetitions="2" base-seed="3" '
                          f'database="{name}.sqlite" {extra}>\n  <axis path="agents.count"><value>1</value><value>3</value></axis>\n'
                          f'  <axis path="agents.sensor[block].range"><value>10</value><value>40</value></axis>\n</sweep>\n')
    return path


for name, extra in (("legacy", 'legacy-range="newest-agent" legacy-kept="70"'), ("plain", "")):
    r = subprocess.run([a.ves, "sweep", write_sweep(name, extra), "--units", "2"], capture_output=True, text=True, env=env,
                       cwd=tmp, timeout=600)
    checks.check(r.returncode == 0, f"sweep {name} runs: {r.stderr.strip()[-300:]}")
legacy = {(r["agents.count"], r["agents.sensor[block].range"], r["repetition"]): r for r in sweep_rows(os.path.join(tmp, "legacy.sqlite"))}
plain = {(r["agents.count"], r["agents.sensor[block].range"], r["repetition"]): r for r in sweep_rows(os.path.join(tmp, "plain.sqlite"))}
checks.check(len(legacy) == 8 and legacy.keys() == plain.keys(), f"8 runs each: {len(legacy)} {len(plain)}")
for key in legacy:
    n, rng, rep = key
    L, P = legacy[key], plain[key]
    checks.check(L["seed"] == P["seed"], f"{key}: same seed in both sweeps")
    if float(rng) != 10 or int(n) == 1:
        checks.check(L["frames"] == P["frames"], f"{key}: the same run in both sweeps ({L['frames']} vs {P['frames']})")
    else:
        # The legacy run is the scenario with agents 0..n-2 at 70 ft.
        path = with_vary(f'<vary first="0" last="{int(n) - 2}" path="sensor[block].range" value="70"/>', count=int(n))
        r = run(a.ves, "run", path, "--json", "--seed", str(L["seed"]))
        j = json.loads(r.stdout) if r.returncode == 0 else {}
        checks.check(j.get("frames") == L["frames"], f"{key}: legacy run = explicit <vary> run ({j.get('frames')} vs {L['frames']})")
bad = os.path.join(tmp, "bad.xml")
open(bad, "w").write(f'<?xml version="1.0"?>\n<sweep name="bad" scenario="{scenario}" legacy-range="newest-agent">\n'
                     f'  <axis path="agents.count"><value>2</value></axis>\n</sweep>\n')
r = run(a.ves, "validate", bad)
checks.check(r.returncode == 2 and "needs one axis on agents.count and one on an agents.sensor" in r.stderr,
             f"legacy-range without a sensor axis is refused: {r.stderr}")
checks.done()
