"""Same scenario and seed: byte-identical placements and traces whatever the
thread count (1, 2 and 4), on the thesis case and on crowded worlds. An
explicit --threads N runs the sense and control phases on N threads even for
the thesis case's 24 agents, so the comparison is not between serial runs."""
import filecmp
import os
import tempfile

from common import Checks, args, run

a = args()
scenarios = os.path.join(a.source, "xml/scenarios")
checks = Checks("thread_determinism")
tmp = tempfile.mkdtemp(prefix="ves-threads-")
cases = [
    ("thesis", "thesis-testcase.xml", ["--seed", "5"], True),
    ("thesis-crowded", "thesis-testcase.xml", ["--seed", "2", "--set", "agents.count=200", "--frames-max", "1500"], True),
    ("diffusion-1k", "diffusion-1k.xml", ["--frames-max", "300"], False),
    # Bullet split into strips stepped in parallel: robots cross the borders
    # and meet across them; blocks are picked up and attached in other strips.
    ("diffusion-1k-regions", "diffusion-1k.xml", ["--frames-max", "300", "--set", "run.physics-regions=4"], False),
    ("thesis-crowded-regions", "thesis-testcase.xml",
     ["--seed", "2", "--set", "agents.count=200", "--frames-max", "1500", "--set", "run.physics-regions=8"], True),
]
for name, file, extra, placements in cases:
    outs = []
    for threads in (1, 2, 4):
        trace = os.path.join(tmp, f"{name}-{threads}.trace.csv")
        cmd = [a.ves, "run", os.path.join(scenarios, file), "--threads", str(threads), "--trace", trace, "--trace-every", "10"] + extra
        place = os.path.join(tmp, f"{name}-{threads}.placements.csv")
        if placements:
            cmd += ["--placements", place]
        r = run(*cmd)
        # exit 1: the crowded case stops at its frame limit unfinished, as intended
        checks.check(r.returncode in (0, 1) and os.path.getsize(trace) > 0 and not r.stderr.strip(),
                     f"{name} with {threads} threads runs: {r.stderr.strip()}")
        outs.append((trace, place))
    for k, threads in ((1, 2), (2, 4)):
        checks.check(filecmp.cmp(outs[0][0], outs[k][0], shallow=False), f"{name}: trace with {threads} threads equals 1 thread")
        if placements:
            checks.check(filecmp.cmp(outs[0][1], outs[k][1], shallow=False), f"{name}: placements with {threads} threads equal 1 thread")
    with open(outs[0][0]) as f:
        rows = sum(1 for _ in f)
    checks.check(rows > 100, f"{name}: the trace has rows to compare ({rows})")
# The regions are not ignored: they change courses (contacts across a border
# are solved on each side), as the scenario says they may.
for name in ("diffusion-1k", "thesis-crowded"):
    checks.check(not filecmp.cmp(os.path.join(tmp, f"{name}-1.trace.csv"), os.path.join(tmp, f"{name}-regions-1.trace.csv"),
                                 shallow=False), f"{name}: physics regions change the trace")
with open(os.path.join(tmp, "thesis-crowded-regions-1.placements.csv")) as f:
    placed = sum(1 for _ in f) - 1
checks.check(placed >= 10, f"thesis-crowded-regions: blocks attached across the strips ({placed})")
for bad in ("0", "65", "two"):
    r = run(a.ves, "run", os.path.join(scenarios, "diffusion-100.xml"), "--set", f"run.physics-regions={bad}")
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2 and len(lines) == 1 and "physics-regions" in lines[0],
                 f"physics-regions={bad} refused in one line naming it: {lines}")
checks.done()
