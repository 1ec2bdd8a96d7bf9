"""The second shipped scenario (a 46-cell plus sign, two-wide arms, 41 x 41 ft arena,
shape inline) completes and builds exactly its shape, correctly ordered."""
import json
import os
import tempfile
import xml.etree.ElementTree as ET

from common import Checks, args, check_build_order, read_placements, run, shape_from_rows

a = args()
scenario = os.path.join(a.source, "xml/scenarios/cross-41.xml")
rows = [r.text.strip() for r in ET.parse(scenario).getroot().find("shape").findall("row")]
shape = shape_from_rows(rows)
checks = Checks("second_scenario")
tmp = tempfile.mkdtemp(prefix="ves-cross-")
for seed in (1, 2, 3):
    out = os.path.join(tmp, f"{seed}.csv")
    r = run(a.ves, "run", scenario, "--json", "--seed", str(seed), "--placements", out)
    checks.check(r.returncode == 0, f"seed {seed}: exit {r.returncode} {r.stdout.strip()} {r.stderr.strip()}")
    if r.returncode:
        continue
    j = json.loads(r.stdout)
    checks.check(j["completed"] and j["blocks_placed"] == len(shape) - 1, f"seed {seed}: completed")
    filled, problems = check_build_order(shape, read_placements(out))
    checks.check(filled == shape, f"seed {seed}: final structure equals the shape")
    checks.check(not problems, f"seed {seed}: {problems[:3]}")
checks.done()
