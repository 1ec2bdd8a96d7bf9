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
checks.done()
