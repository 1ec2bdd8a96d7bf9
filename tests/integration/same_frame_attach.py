"""Two agents may ask to attach in the same frame. Each request is judged on the
structure as the requests before it left it: with no hop latency, a request
that would break the separation rule because of one granted a moment earlier
in the same frame is refused. Under the thesis-text avoidance rules seed 8 at
range 40 was a run where, before this was so, two agents filled both ends of
one column of the west arm in one frame, leaving a one-cell slot no agent
could fill. The 2008 rules (now the default) take other courses, so the seeds
are ones found with them (seeds 1..60 at range 40): each has two blocks
attached in one frame, and every run must still build exactly the shape with
no rule broken. Seed 8 stays, with thesis-text avoidance, as one more case."""
import json
import os
import tempfile

from common import Checks, args, check_build_order, read_placements, read_shape, run

a = args()
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
shape = read_shape(os.path.join(a.source, "share/shapes/diamond-3.shape"))
checks = Checks("same_frame_attach")
tmp = tempfile.mkdtemp(prefix="ves-same-frame-")
shared_frames = 0
for seed, mode in ((11, "2008"), (20, "2008"), (36, "2008"), (54, "2008"), (8, "thesis-text")):
    out = os.path.join(tmp, f"p-{seed}-{mode}.csv")
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--set", "agents.sensor[block].range=40",
            "--set", f"agents.avoidance.mode={mode}", "--frames-max", "60000", "--placements", out)
    checks.check(r.returncode == 0, f"seed {seed} ({mode}): exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode != 0:
        continue
    j = json.loads(r.stdout)
    checks.check(j["completed"], f"seed {seed} ({mode}): completed ({j.get('reason', '')})")
    placements = read_placements(out)
    filled, problems = check_build_order(shape, placements)
    checks.check(filled == shape, f"seed {seed} ({mode}): final structure equals the shape")
    checks.check(not problems, f"seed {seed} ({mode}): {problems[:3]}")
    frames = [p[0] for p in placements]
    shared_frames += len(frames) - len(set(frames))
checks.check(shared_frames > 0, "some runs attach two blocks in one frame (the case under test happens)")
checks.done()
