"""Werfel's four block kinds and failure injection.

1. Every kind builds the diamond (seed on its tip) and cross-41 (seed on its
   outline), and the kinds that locate from labels also the thesis diamond
   with its seed in the middle, at 1/4/12/24 agents x seeds 1-5; the
   independent checker finds every placement connected and no separation-rule
   gap. Inert blocks refuse a seed with no face on the outline, in one line.
   ordered-holes builds the ring, the two-hole frame and the letter A the same
   way (no block between two placed blocks, none shut out); the other kinds
   refuse shapes with holes in one line.
2. <faults>: each fault draws from its own streams (a fault that does not
   apply to a kind, or a rate too low to strike, leaves the run byte for byte
   as it was); failed agents stand still for good and the run ends with
   completed false and a reason, not at frames-max; paused agents go on;
   lost messages can break the separation rule, which ends the run with that
   reason; bad <faults> values are refused with file:line:col."""
import concurrent.futures
import csv
import json
import math
import os
import re
import tempfile

from common import Checks, args, check_build_order, read_placements, read_shape, run, shape_from_rows

a = args()
src = a.source
checks = Checks("block_kinds")
tmp = tempfile.mkdtemp(prefix="ves-kinds-")
KINDS = ("inert", "labelled", "relabelable", "communicating-blocks")
diamond = read_shape(os.path.join(src, "share/shapes/diamond-3.shape"))
diamond_rows = [l.rstrip() for l in open(os.path.join(src, "share/shapes/diamond-3.shape")) if l.strip() and not l.startswith(";")]
diamond_tip = shape_from_rows(diamond_rows, seed=(0, 3))
cross_rows = [".....##.....", ".....##.....", ".....##.....", "....####....", "############",
              "############", "....####....", "....####....", ".....##.....", ".....##....."]
cross = shape_from_rows(cross_rows, seed=(0, 5))
# The thesis case names communicating-blocks' hop-latency, which the other kinds do not take.
thesis = os.path.join(tmp, "thesis-testcase.xml")
open(thesis, "w").write(open(os.path.join(src, "xml/scenarios/thesis-testcase.xml")).read().replace(' hop-latency="0"', ""))
worlds = {
    "kinds-diamond": (os.path.join(src, "xml/scenarios/kinds-diamond.xml"), diamond_tip, KINDS),
    "kinds-cross": (os.path.join(src, "xml/scenarios/kinds-cross.xml"), cross, KINDS),
    "thesis-testcase": (thesis, diamond, KINDS[1:]),
}
for hole in ("ring", "frame-two-holes", "letter-a"):
    worlds[f"holes-{hole}"] = (os.path.join(src, f"xml/scenarios/holes-{hole}.xml"),
                               read_shape(os.path.join(src, f"share/shapes/{hole}.shape")), ("ordered-holes",))


def one(world, kind, agents, seed):
    scenario, _, _ = worlds[world]
    out = os.path.join(tmp, f"p-{world}-{kind}-{agents}-{seed}.csv")
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--set", f"structure.plugin={kind}",
            "--set", f"agents.count={agents}", "--placements", out)
    return world, kind, agents, seed, r, out


jobs = [(w, k, n, s) for w, (_, _, kinds) in worlds.items() for k in kinds for n in (1, 4, 12, 24) for s in range(1, 6)]
frames = {}
with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
    for world, kind, agents, seed, r, out in pool.map(lambda j: one(*j), jobs):
        tag = f"{world} {kind} agents={agents} seed={seed}"
        if r.returncode != 0:
            checks.check(False, f"{tag}: exit {r.returncode}: {r.stdout.strip()[-300:]} {r.stderr.strip()}")
            continue
        j = json.loads(r.stdout)
        shape = worlds[world][1]
        checks.check(j["completed"] and j["blocks_placed"] == len(shape) - 1, f"{tag}: completed ({j.get('reason', '')})")
        filled, problems = check_build_order(shape, read_placements(out))
        checks.check(filled == shape, f"{tag}: final structure equals the shape")
        checks.check(not problems, f"{tag}: {problems[:3]}")
        frames.setdefault((world, kind), []).append(j["frames"])
for key in sorted(frames):
    v = frames[key]
    print(f"{key[0]:16s} {key[1]:21s} mean {sum(v) / len(v):8.0f} frames over {len(v)} runs")

# Inert blocks need the seed on the outline.
r = run(a.ves, "run", worlds["thesis-testcase"][0], "--set", "structure.plugin=inert")
lines = r.stderr.strip().splitlines()
checks.check(r.returncode == 2 and len(lines) == 1 and "thesis-testcase.xml:" in lines[0] and "outline" in lines[0],
             f"inert with the seed in the middle refused in one line: {r.returncode} {r.stderr!r}")

r = run(a.ves, "run", worlds["holes-ring"][0], "--set", "structure.plugin=labelled")
lines = r.stderr.strip().splitlines()
checks.check(r.returncode == 2 and len(lines) == 1 and "holes-ring.xml:" in lines[0] and "has a hole" in lines[0]
             and "ordered-holes" in lines[0], f"a ring refused by labelled blocks in one line: {r.returncode} {r.stderr!r}")

# --- faults ---
faults = os.path.join(src, "xml/scenarios/kinds-faults.xml")


def faulty(*sets, seed=3, trace=None, frames_max=None):
    out = os.path.join(tmp, "f-" + "-".join(s.replace("=", "_").replace(".", "_") for s in sets) + f"-{seed}.csv")
    argv = ["run", faults, "--json", "--seed", str(seed), "--placements", out]
    for s in sets:
        argv += ["--set", s]
    if trace:
        argv += ["--trace", trace, "--trace-every", "10"]
    if frames_max:
        argv += ["--frames-max", str(frames_max)]
    r = run(a.ves, *argv)
    return r, (json.loads(r.stdout) if r.returncode in (0, 1) and r.stdout.startswith("{") else None), out


def placements_text(path):
    return open(path).read() if os.path.exists(path) else None


for kind, unrelated in (("labelled", "faults.message-loss=0.5"), ("communicating-blocks", "faults.misread=0.5"),
                        ("relabelable", "faults.agent-failure=0.0000001")):
    _, j0, p0 = faulty(f"structure.plugin={kind}")
    _, j1, p1 = faulty(f"structure.plugin={kind}", unrelated)
    checks.check(j0 and j1 and j0["frames"] == j1["frames"] and placements_text(p0) == placements_text(p1),
                 f"{kind}: {unrelated} changes nothing ({j0 and j0['frames']} vs {j1 and j1['frames']} frames)")

# Agent failures: failed agents stand still; the run ends early with a reason.
trace = os.path.join(tmp, "failed-trace.csv")
r, j, _ = faulty("structure.plugin=labelled", "faults.agent-failure=3", trace=trace)
checks.check(j is not None and not j["completed"] and j["frames"] < 300000 and j.get("reason"),
             f"agent failures end the run with a reason: {r.stdout[-300:]}")
where, farthest, dropped = {}, {}, 0
for row in csv.DictReader(open(trace)):
    k = row["agent"]
    if row["mode"] != "failed":
        continue
    p = (float(row["x"]), float(row["y"]))
    if k not in where:
        where[k] = (p, row["holding"])
    farthest[k] = max(farthest.get(k, 0.0), math.dist(where[k][0], p))
    dropped += row["holding"] != where[k][1]
checks.check(len(where) >= 6, f"most of the 12 agents failed at 3 failures a minute ({len(where)})")
# A failed agent stops where it is and stays an obstacle (others may jostle it a little).
checks.check(where and max(farthest.values()) < 1.5, f"failed agents stay where they failed: {farthest}")
checks.check(dropped == 0, f"failed agents keep what they carry ({dropped} changes)")
checks.check(any(v[1] == "1" for v in where.values()) or "blocks are left" not in (j or {}).get("reason", ""),
             "a run that ran out of blocks had blocks on failed agents")

# Pauses: agents stop for a while and go on; the run still completes.
trace = os.path.join(tmp, "paused-trace.csv")
r, j, _ = faulty("structure.plugin=relabelable", "faults.pause-rate=2", "faults.pause-seconds=5", trace=trace)
checks.check(j is not None and j["completed"], f"a run with pauses completes: {r.stdout[-300:]}")
resumed = set()
paused = set()
for row in csv.DictReader(open(trace)):
    if row["mode"] == "paused":
        paused.add(row["agent"])
    elif row["agent"] in paused:
        resumed.add(row["agent"])
checks.check(len(paused) >= 3 and resumed, f"agents paused ({len(paused)}) and went on ({len(resumed)})")

# Lost messages: stale maps break the rule on some seeds; such a run ends there, with that reason.
broken = 0
for seed in range(1, 9):
    r, j, p = faulty("structure.plugin=communicating-blocks", "faults.message-loss=0.6", seed=seed)
    if j is None:
        checks.check(False, f"message loss seed {seed}: exit {r.returncode} {r.stderr}")
        continue
    if not j["completed"]:
        checks.check("separation rule broken" in j.get("reason", "") and j["frames"] < 300000,
                     f"message loss seed {seed}: ended early, naming the rule: {j.get('reason')}")
        broken += 1
        _, problems = check_build_order(diamond_tip, read_placements(p))
        checks.check(any("separation rule" in q for q in problems), f"seed {seed}: the checker sees the gap too")
checks.check(broken >= 1, f"losing 60 % of messages broke the rule in some of 8 runs ({broken})")

# Misread labels: a run completes or ends with a reason.
for seed in (1, 2, 3):
    r, j, p = faulty("structure.plugin=labelled", "faults.misread=0.2", seed=seed)
    checks.check(j is not None and (j["completed"] or j.get("reason")), f"misread seed {seed}: {r.stdout[-200:]}")

# Checkpoints: every kind's state (tours, records, fault streams) restores exactly.
for scenario, sets in ((worlds["kinds-diamond"][0], ["structure.plugin=inert"]),
                       (worlds["kinds-diamond"][0], ["structure.plugin=relabelable"]),
                       (worlds["holes-ring"][0], []),
                       (faults, ["structure.plugin=labelled", "faults.agent-failure=0.3", "faults.misread=0.05",
                                 "faults.pause-rate=1"]),
                       (faults, ["structure.plugin=communicating-blocks", "faults.message-loss=0.2"])):
    d = tempfile.mkdtemp(dir=tmp)
    argv = ["run", scenario, "--json", "--seed", "4"] + [x for v in sets for x in ("--set", v)]
    full = os.path.join(d, "full.csv")
    r = run(a.ves, *argv, "--checkpoint-every", "1500", "--checkpoint", os.path.join(d, "ck"), "--placements", full)
    files = sorted(os.listdir(os.path.join(d, "ck"))) if os.path.isdir(os.path.join(d, "ck")) else []
    tag = f"{os.path.basename(scenario)} {sets}"
    if not r.stdout.startswith("{") or len(files) < 2:
        checks.check(False, f"{tag}: run with checkpoints: {r.stderr} {files}")
        continue
    j = json.loads(r.stdout)
    again = os.path.join(d, "again.csv")
    r2 = run(a.ves, *argv, "--restore", os.path.join(d, "ck", files[1]), "--placements", again)
    j2 = json.loads(r2.stdout) if r2.stdout.startswith("{") else {}
    checks.check(open(full).read() == open(again).read() and j2.get("frames") == j["frames"] and
                 j2.get("reason") == j.get("reason"),
                 f"{tag}: restored at {files[1]} ends as the run did ({j['frames']} vs {j2.get('frames')}) {r2.stderr}")

# Agents touch blocks in parallel (each in its own slot): placements are the same on 1, 2 and 4 threads.
for kind, extra in (("relabelable", ["--set", "faults.misread=0.05"]), ("inert", ["--set", "faults.pause-rate=1"])):
    outs = []
    for threads in (1, 2, 4):
        out = os.path.join(tmp, f"threads-{kind}-{threads}.csv")
        r = run(a.ves, "run", faults, "--seed", "6", "--threads", str(threads), "--set", f"structure.plugin={kind}",
                "--set", "agents.count=24", *extra, "--placements", out)
        outs.append(open(out).read() if os.path.exists(out) else f"missing: {r.stderr}")
    checks.check(outs[0] == outs[1] == outs[2] and outs[0].count("\n") > 5, f"{kind}: same placements on 1, 2 and 4 threads")

# Bad <faults> values: one line with file:line:col, exit 2, for ves run and ves validate.
for attr, value in (("misread", "2"), ("agent-failure", "-1"), ("pause-seconds", "0"), ("message-loss", "x")):
    text = re.sub(f' {attr}="[^"]*"', f' {attr}="{value}"', open(faults).read(), count=1)
    bad = os.path.join(tmp, f"bad-{attr}.xml")
    open(bad, "w").write(text)
    for cmd in ("run", "validate"):
        r = run(a.ves, cmd, bad)
        lines = r.stderr.strip().splitlines()
        checks.check(r.returncode == 2 and len(lines) == 1 and "bad-" + attr + ".xml:" in lines[0] and attr in lines[0],
                     f"{cmd} {attr}={value}: one line naming file:line and the attribute: {r.returncode} {r.stderr!r}")
checks.done()
