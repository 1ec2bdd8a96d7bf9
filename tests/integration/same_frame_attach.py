"""Two agents may ask to attach in the same frame. Each request is judged on the
structure as the requests before it left it: with no hop latency, a request
that would break the separation rule because of one granted a moment earlier
in the same frame is refused. Seed 8 at range 40 is a run where, before this
was so, two agents filled both ends of one column of the west arm in one
frame, leaving a one-cell slot no agent could fill; the others have same-frame
attachments that are both allowed."""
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
for seed in (8, 17, 27, 35):
    out = os.path.join(tmp, f"p-{seed}.csv")
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--set", "agents.sensor[block].range=40",
            "--frames-max", "60000", "--placements", out)
    checks.check(r.returncode == 0, f"seed {seed}: exit {r.returncode}: {r.stderr.strip()}")
    if r.returncode != 0:
        continue
    j = json.loads(r.stdout)
    checks.check(j["completed"], f"seed {seed}: completed ({j.get('reason', '')})")
    placements = read_placements(out)
    filled, problems = check_build_order(shape, placements)
    checks.check(filled == shape, f"seed {seed}: final structure equals the shape")
    checks.check(not problems, f"seed {seed}: {problems[:3]}")
    frames = [p[0] for p in placements]
    shared_frames += len(frames) - len(set(frames))
checks.check(shared_frames > 0, "some runs attach two blocks in one frame (the case under test happens)")
checks.done()
