"""Bad scenarios fail before the run: exit 2, one line naming the file and the fault,
and no output file left behind."""
import os
import re
import tempfile

from common import Checks, args, run

a = args()
checks = Checks("bad_scenarios")
d = os.path.join(a.data, "scenarios")
tmp = tempfile.mkdtemp(prefix="ves-bad-")
expect = {
    "hole.xml": r"hole at cell",
    "slot.xml": r"one-cell-wide gap at cell \(1, 1\)",
    "seed-outside.xml": r"seed cell .* is outside the shape",
    "few-blocks.xml": r"needs 24 free blocks besides the seed; <blocks count> is 10",
    "unknown-label.xml": r"unknown sensor plugin 'laser-scanner'; known: block-link, camera, colour-detector, food-item, hold, light, motor-ground, perimeter, positioning, proximity-ring, range-and-bearing, ray-proximity, sonar-ring",
    "negative-range.xml": r"sensor 'block' \(colour-detector\): parameter 'range' must be >= 0, got -5",
}
for name, pattern in expect.items():
    path = os.path.join(d, name)
    out = os.path.join(tmp, name + ".csv")
    r = run(a.ves, "run", path, "--placements", out, "--trace", out + ".trace", timeout=30)
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2, f"{name}: exit code {r.returncode}, want 2")
    checks.check(len(lines) == 1, f"{name}: one line on stderr, got {lines}")
    checks.check(bool(lines) and lines[0].startswith(f"ves: {path}:"), f"{name}: names the file: {lines}")
    checks.check(bool(lines) and re.search(pattern, lines[0]) is not None, f"{name}: says why: {lines}")
    checks.check(r.stdout == "", f"{name}: nothing on stdout (no run happened): {r.stdout!r}")
    checks.check(not any(f.startswith(name) for f in os.listdir(tmp)), f"{name}: no output file left behind")
    v = run(a.ves, "validate", path, timeout=30)
    checks.check(v.returncode == 2 and re.search(pattern, v.stderr), f"{name}: ves validate agrees: {v.stderr.strip()}")
checks.done()
