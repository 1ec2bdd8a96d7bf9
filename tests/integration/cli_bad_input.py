"""ves validate / ves run on bad input: one clear line naming file:line:col (or the
parameter), exit code 2, quickly, no partial output. ves plugins lists everything."""
import os
import re
import tempfile
import time

from common import Checks, args, run

a = args()
checks = Checks("cli_bad_input")
d = a.data
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
cases = {
    "malformed.xml": r":3:\d+: ",
    "unknown-element.xml": r":4:\d+: .*gravity",
    "out-of-range.xml": r":4:\d+: .*attribute 'mass' of <blocks>",
    "external-entity.xml": r":2:\d+: DOCTYPE declarations are not allowed",
    "entity-bomb.xml": r":2:\d+: DOCTYPE declarations are not allowed",
    "binary.xml": r":1:1: NUL byte",
    "empty.xml": r":1:1: document is empty",
    "unknown-plugin.xml": r":10:\d+: unknown sensor plugin 'lidar'; known: ",
}
for name, pattern in cases.items():
    path = os.path.join(d, name)
    t0 = time.monotonic()
    r = run(a.ves, "validate", path, timeout=30)
    took = time.monotonic() - t0
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2, f"{name}: exit {r.returncode}")
    checks.check(len(lines) == 1 and lines[0].startswith(f"ves: {path}:"), f"{name}: one line naming the file: {lines}")
    checks.check(bool(lines) and re.search(pattern, lines[0]) is not None, f"{name}: {lines} !~ {pattern}")
    checks.check(took < 10, f"{name}: answered in {took:.1f}s")
ok = run(a.ves, "validate", scenario, os.path.join(a.source, "xml/scenarios/cross-41.xml"))
checks.check(ok.returncode == 0 and ok.stdout.count(": ok (scenario)") == 2, f"shipped scenarios validate: {ok.stdout} {ok.stderr}")
mixed = run(a.ves, "validate", scenario, os.path.join(d, "empty.xml"))
checks.check(mixed.returncode == 2 and "ok (scenario)" in mixed.stdout, "a mix reports each file and fails")

tmp = tempfile.mkdtemp(prefix="ves-cli-")
out = os.path.join(tmp, "p.csv")
for bad, pattern in [
    ("agents.sensor[blok].range=5", r"--set agents.sensor\[blok\].range=5: no <sensor label=\"blok\"> .*sensor\[block\]"),
    ("agents.count=zero", r"--set agents.count=zero: .*'zero'"),
    ("agents.count=0", r"--set agents.count=0: "),
    ("agents.sensor[block].rnage=5", r"^ves: --set agents.sensor\[block\].rnage=5: sensor 'block' \(colour-detector\) has no parameter 'rnage' \(did you mean 'range'\?\); its parameters are: colour, "),
    # A value from the command line is blamed on the assignment, not on the file.
    ("agents.sensor[block].range=-1", r"^ves: --set agents.sensor\[block\].range=-1: .*parameter 'range' must be >= 0, got -1"),
    ("agents.controller.speed=-4", r"^ves: --set agents.controller.speed=-4: controller \(builder\): parameter 'speed' must be >= 0"),
    ("agents.controller.speed=400", r"^ves: --set agents.controller.speed=400: .*more than half its size"),
    # A name misspelt on the command line: the --set is blamed, and the name it meant offered.
    ("agents.controller.sped=4", r"^ves: --set agents.controller.sped=4: controller \(builder\) has no parameter 'sped' \(did you mean 'speed'\?\)"),
    ("count=3", r"a path names an element and an attribute"),
]:
    r = run(a.ves, "run", scenario, "--set", bad, "--placements", out)
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2, f"--set {bad}: exit {r.returncode}")
    checks.check(len(lines) == 1 and re.search(pattern, lines[0]) is not None, f"--set {bad}: {lines}")
    checks.check(not os.listdir(tmp), f"--set {bad}: no output file left behind")
r = run(a.ves, "run", "/nonexistent/scenario.xml")
checks.check(r.returncode == 2 and "/nonexistent/scenario.xml: cannot read" in r.stderr, f"missing file: {r.stderr}")
r = run(a.ves, "run", scenario, "--frames-max", "many")
checks.check(r.returncode == 2, f"bad option value: exit {r.returncode}")

p = run(a.ves, "plugins")
checks.check(p.returncode == 0, "ves plugins runs")
for kind, label in [("world", "construction"), ("sensor", "sonar-ring"), ("sensor", "colour-detector"), ("sensor", "hold"),
                    ("sensor", "perimeter"), ("sensor", "ray-proximity"), ("structure", "communicating-blocks"),
                    ("structure", "inert"), ("structure", "labelled"), ("structure", "relabelable"),
                    ("structure", "ordered-holes"), ("sensor", "camera"), ("avoidance", "vff"), ("controller", "builder"),
                    ("sensor", "positioning"), ("sensor", "block-link"), ("actuator", "holonomic"),
                    ("actuator", "differential-drive"), ("actuator", "gripper"), ("controller", "python")]:
    checks.check(re.search(rf"^{kind} {label} — \S", p.stdout, re.M) is not None, f"ves plugins lists {kind} {label}")
checks.check(re.search(r"^    range \(real, default 72.12 ft, 0 to 1e\+06\) ", p.stdout, re.M) is not None, "parameters with type, default, unit and limits")
one = run(a.ves, "plugins", "vff")
checks.check(one.returncode == 0 and one.stdout.startswith("avoidance vff") and "wall-follow-angle" in one.stdout, "ves plugins LABEL")
x = run(a.ves, "plugins", "--xml")
xml_file = os.path.join(tmp, "plugins.xml")
open(xml_file, "w").write(x.stdout)
v = run(a.ves, "validate", xml_file)
checks.check(x.returncode == 0 and v.returncode == 0 and "ok (plugins)" in v.stdout, f"ves plugins --xml is a valid document: {v.stderr}")
listed = len(re.findall(r"^\S+ \S+ — \S", p.stdout, re.M))
checks.check(listed >= 23 and x.stdout.count("<plugin ") == listed and 'name="range" type="real" default="72.12" unit="ft"' in x.stdout,
             f"--xml lists every plugin and parameter ({x.stdout.count('<plugin ')} of {listed})")
checks.check('<plugin kind="controller" label="python"' in x.stdout and "<other-parameters>" in x.stdout,
             "--xml says the python controller takes any other attribute")
os.remove(xml_file)
none = run(a.ves, "plugins", "warp-drive")
checks.check(none.returncode == 2, "ves plugins with an unknown label fails")
checks.done()
