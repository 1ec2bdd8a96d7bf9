"""Same scenario and seed: byte-identical placements and the same frame count.
A different seed gives a different run."""
import filecmp
import json
import os
import tempfile

from common import Checks, args, run

a = args()
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
checks = Checks("determinism")
tmp = tempfile.mkdtemp(prefix="ves-det-")
for agents in (1, 12, 24):
    outs, results = [], []
    for k, seed in enumerate((7, 7, 8)):
        out = os.path.join(tmp, f"{agents}-{k}.csv")
        r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--set", f"agents.count={agents}", "--placements", out)
        checks.check(r.returncode == 0, f"agents={agents} run {k}: {r.stderr.strip()}")
        outs.append(out)
        results.append(json.loads(r.stdout) if r.returncode == 0 else {})
    checks.check(filecmp.cmp(outs[0], outs[1], shallow=False), f"agents={agents}: placements identical for the same seed")
    checks.check(results[0].get("frames") == results[1].get("frames"), f"agents={agents}: same frame count")
    checks.check(not filecmp.cmp(outs[0], outs[2], shallow=False), f"agents={agents}: another seed differs")
checks.done()
