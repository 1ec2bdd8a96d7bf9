"""A list of hostile inputs that grows: bad documents and bad command lines, each
refused with exit 2 and one line starting 'ves: ', leaving every file it did not
make as it was; then the large hostile documents again, against a live session's
conductor, which must keep serving; and the session's servers die with it.

Add a case to CASES (command lines) or DOCUMENTS (files) for every new way found
to make VES misbehave."""
import hashlib
import os
import re
import shutil
import signal
import stat
import subprocess
import sys
import tempfile

from common import Checks, args, free_port_base, process_gone, start_session, wait_gone

a = args()
a.source, a.data, a.ves = (os.path.abspath(p) for p in (a.source, a.data, a.ves))
checks = Checks("hostile_inputs")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
quick = os.path.join(a.source, "xml/sweeps/thesis-quick.xml")
work = tempfile.mkdtemp(prefix="ves-hostile-")
docs = os.path.join(work, "docs")
os.mkdir(docs)
thesis = open(scenario).read()


def doc(name, text, mode="w"):
    path = os.path.join(docs, name)
    with open(path, mode) as f:
        f.write(text)
    return path


def variant(name, old, new, count=1):
    assert old in thesis, old
    return doc(name, thesis.replace(old, new, count))


# The user's own files, which no refused command may touch.
os.mkdir(os.path.join(work, "user-folder"))
for name, text in [("user-folder/notes.txt", "mine\n"), ("results.csv", "a,b\n1,2\n"), ("user-folder/frame-x.png", "not VES's")]:
    with open(os.path.join(work, name), "w") as f:
        f.write(text)
with open(os.path.join(work, "not-a-database.sqlite"), "w") as f:
    f.write("just text\n")
os.mkfifo(os.path.join(docs, "fifo.xml"))
shutil.copy(scenario, os.path.join(docs, "good.xml"))

big_name = doc("huge-root-name.xml", "<" + "x" * 1_000_000 + "/>")
DOCUMENTS = [
    # (file, regex its one line must match)
    (big_name, r"no declaration found for element 'x{20}.*\(1000000 characters\)|no declaration found"),
    (doc("deep-nesting.xml", "<scenario name='x'>" + "<description>" * 100_000), r":1:\d+: "),
    (doc("deep-valid-prefix.xml", "<command name='x'>" + "<data name='d'>" * 5000), r":1:\d+: "),
    (doc("huge-attribute.xml", f"<scenario name='{'n' * 1_000_000}'/>"), r":1:\d+: "),
    (doc("many-attributes.xml", "<scenario " + " ".join(f"a{i}='1'" for i in range(20000)) + "/>"), r":1:\d+: "),
    (doc("oversize.xml", "<scenario name='x'>" + " " * (9 << 20) + "</scenario>"), r"over the limit"),
    (doc("unclosed.xml", thesis[: len(thesis) // 2]), r":\d+:\d+: "),
    (doc("utf16.xml", "\ufeff<scenario/>".encode("utf-16"), "wb"), r": "),
    (doc("bad-utf8.xml", b"<scenario name='\xff\xfe'/>", "wb"), r":1:\d+: "),
    (doc("wrong-root.xml", "<sweep name='s' scenario='x.xml'/>"), r""),
    (doc("xinclude.xml", '<scenario xmlns:xi="http://www.w3.org/2001/XInclude" name="x"><xi:include href="/etc/passwd"/></scenario>'), r":1:\d+: "),
    (doc("schema-location.xml", '<scenario xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://example.invalid/evil.xsd" name="x"/>'), r": "),
    (doc("pi-and-comment-only.xml", "<?xml version='1.0'?><!-- nothing -->"), r": "),
    (variant("agents-zero.xml", '<agents count="24"', '<agents count="0"'), r"attribute 'count' of <agents> must be at least 1 \(got '0'\)"),
    (variant("agents-word.xml", '<agents count="24"', '<agents count="two"'), r"must be a whole number \(got 'two'\)"),
    (variant("agents-negative.xml", '<agents count="24"', '<agents count="-3"'), r"count"),
    (variant("agents-huge.xml", '<agents count="24"', '<agents count="99999999999999999999999"'), r"count"),
    (variant("agents-billion.xml", '<agents count="24"', '<agents count="2000000000"'), r"bodies|count"),
    (variant("blocks-huge.xml", '<blocks count="24"', '<blocks count="1999999999"'), r"bodies|count"),
    (variant("mass-negative.xml", 'mass="1" friction', 'mass="-1" friction'), r"must be greater than 0 \(got '-1'\)"),
    (variant("timestep-word.xml", 'timestep="0.016666666666666666"', 'timestep="fast"'), r"must be a number \(got 'fast'\)"),
    (variant("seed-fraction.xml", 'seed="1"', 'seed="1.5"'), r"attribute 'seed' of <run> must be a whole number"),
    (variant("empty-name.xml", 'name="thesis-testcase"', 'name=""'), r"attribute 'name' of <scenario>"),
    (variant("shape-missing.xml", 'file="diamond-3.shape"', 'file="no-such.shape"'), r"shape file 'no-such.shape' not found"),
    (variant("shape-escape.xml", 'file="diamond-3.shape"', 'file="/etc/passwd"'), r"shape"),
    (variant("shape-folder.xml", 'file="diamond-3.shape"', 'file="."'), r"shape"),
    (variant("arena-huge.xml", 'arena-width="51"', 'arena-width="1e12"'), r"arena-width"),
    (variant("arena-nan.xml", 'arena-width="51"', 'arena-width="NaN"'), r"arena-width|number"),
    (variant("range-inf.xml", 'range="70"', 'range="INF"'), r"range|number"),
    (variant("unknown-world.xml", 'plugin="construction"', 'plugin="moon"'), r"unknown world plugin 'moon'"),
    (variant("plugin-path.xml", 'plugin="builder"', 'plugin="../../tmp/evil.so"'), r"attribute 'plugin' of <controller>"),
    (variant("duplicate-label.xml", '<sensor label="site"', '<sensor label="block"'), r"duplicate sensor label 'block'"),
    (variant("unknown-param.xml", 'repulsion="1"', 'repulsion="1" warp="9"'), r"no parameter 'warp'"),
    (variant("frames-max-zero.xml", 'frames-max="200000"', 'frames-max="0"'), r"frames-max"),
    (variant("phase-huge.xml", 'rays="18" range="72.12"', 'rays="18" range="72.12" phase="1e16"'), r"parameter 'phase' must be <= 360"),
    # (On the uniform placement: the 2008 grid refuses a 100 ft agent first, for the arena it needs.)
    (doc("agents-vast.xml", thesis.replace('<agents count="24" size="1"', '<agents count="24" size="100"')
         .replace('placement="2008"', 'placement="uniform"')), r"agents of size 100 do not fit"),
    (variant("speed-absurd.xml", 'speed="4"', 'speed="1e308"'), r"parameter 'speed' must be <="),
    (variant("timestep-huge.xml", 'timestep="0.016666666666666666"', 'timestep="1e6"'), r"timestep.*at most 0.25"),
    (doc("empty-sweep.xml", f"<sweep name='s' scenario='{scenario}' database='s.sqlite'><axis path='agents.count'/></sweep>"), r": "),
    (doc("sweep-bad-path.xml", f"<sweep name='s' scenario='{scenario}' database='s.sqlite'><axis path='agents.cnt' from='1' to='2'/></sweep>"), r"agents.cnt"),
    (doc("sweep-backwards.xml", f"<sweep name='s' scenario='{scenario}' database='s.sqlite'><axis path='agents.count' from='9' to='2'/></sweep>"), r": "),
    (doc("sweep-self.xml", "<sweep name='s' scenario='sweep-self.xml' database='s.sqlite'><axis path='agents.count' from='1' to='2'/></sweep>"), r": "),
]
for name in ["malformed.xml", "unknown-element.xml", "out-of-range.xml", "external-entity.xml", "entity-bomb.xml",
             "binary.xml", "empty.xml", "unknown-plugin.xml", "scenarios/hole.xml", "scenarios/few-blocks.xml",
             "scenarios/seed-outside.xml", "scenarios/negative-range.xml", "scenarios/unknown-label.xml"]:
    DOCUMENTS.append((os.path.join(a.data, name), r": "))

good = os.path.join(docs, "good.xml")
CASES = [
    # (argv, regex its one line must match)
    (["runn", good], r"unknown command 'runn' for ves; did you mean 'run'\?"),
    (["ctl", "stpe", "5"], r"unknown command 'stpe' for ves ctl; did you mean 'step'\?"),
    (["frobnicate"], r"unknown command 'frobnicate'"),
    (["ctl", "step", "-5"], r"frames: must be from 0 to 4294967295, got -5"),
    (["ctl", "step", "5x"], r"frames: must be a whole number"),
    (["ctl", "wait-complete", "--timeout", "-1"], r"--timeout: must be a number of at least 0"),
    (["run", good, "--seed", "-1"], r"--seed: must be at least 0, got -1"),
    (["run", good, "--seed", "1e3"], r"--seed: must be a whole number"),
    (["run", good, "--frames-max", "0"], r"--frames-max: must be at least 1, got 0"),
    (["run", good, "--frames-max", "-1"], r"--frames-max: must be at least 1"),
    (["run", good, "--every", "0", "--snapshot", "x.png"], r"--every: must be at least 1, got 0"),
    (["run", good, "--trace-every", "0", "--trace", "t.csv"], r"--trace-every: must be at least 1"),
    (["run", good, "--fps", "0", "--record", "x.mp4"], r"--fps: must be from 1 to 240"),
    (["run", good, "--size", "0x0", "--snapshot", "x.png"], r"--size 0x0"),
    (["run", good, "--size", "640x480x3", "--snapshot", "x.png"], r"--size"),
    (["run", good, "--size", "99999x99999", "--snapshot", "x.png"], r"--size"),
    (["run", good, "--camera", "side", "--snapshot", "x.png"], r"camera 'side'"),
    (["run", good, "--camera", "follow:99", "--snapshot", "x.png"], r"there are only 24 agents"),
    (["run", good, "--camera", "follow:99999999999999999999", "--snapshot", "x.png"], r"camera"),
    (["run", good, "--overlay", "sparkles", "--snapshot", "x.png"], r"overlay 'sparkles'"),
    (["run", good, "--set", "agents.count=0"], r"--set agents.count=0"),
    (["run", good, "--set", "agents.count"], r"expected PATH=VALUE"),
    (["run", good, "--set", "x"], r"expected PATH=VALUE"),
    (["run", good, "--set", "=5"], r"expected an element or attribute name"),
    (["run", good, "--set", "agents.count=" + "9" * 5000], r"count"),
    (["run", good, "--set", "a" * 100_000 + ".b=1"], r"\(100000 characters\)|no <a"),
    (["run", good, "--set", "agents.sensor[" + "[" * 1000 + "].range=1"], r"label|sensor"),
    (["run", good, "--snapshot", "/nonexistent/dir/x.png"], r"--snapshot /nonexistent/dir/x.png: folder '/nonexistent/dir' does not exist"),
    (["run", good, "--snapshot", "user-folder"], r"--snapshot user-folder: is a folder"),
    (["run", good, "--placements", "/nonexistent/p.csv"], r"--placements /nonexistent/p.csv: folder"),
    (["run", good, "--trace", "user-folder/"], r"--trace user-folder/: expected a file name"),
    (["run", good, "--record", "/nonexistent/v.mp4"], r"--record /nonexistent/v.mp4: folder"),
    (["run", good, "--frames", "user-folder"], r"--frames user-folder: the folder is not empty"),
    (["run", good, "--frames", "user-folder/"], r"--frames user-folder/: the folder is not empty"),
    (["run", good, "--frames", "."], r"--frames \.: the folder is not empty"),
    (["run", good, "--frames", "results.csv"], r"--frames results.csv: exists and is not a folder"),
    (["run", good, "--frames", "/nonexistent/a/b"], r"folder '/nonexistent/a' does not exist"),
    (["run", docs], r"is a directory"),
    (["run", os.path.join(docs, "fifo.xml")], r"fifo.xml"),
    (["run", "/nonexistent/scenario.xml"], r"/nonexistent/scenario.xml: cannot read"),
    (["validate", "/dev/null"], r"/dev/null"),
    (["validate"], r"files is required|required"),
    (["plugins", "warp-drive"], r"warp-drive"),
    (["report", "not-a-database.sqlite"], r"not-a-database.sqlite: is not a VES results database"),
    (["report", "missing.sqlite"], r"missing.sqlite: no such database"),
    (["report", "user-folder"], r"user-folder: is not a file"),
    (["report", "not-a-database.sqlite", "--out", "/nonexistent/a/b"], r"--out /nonexistent/a/b: folder"),
    (["ctl", "frame", "/nonexistent/a.png"], r"frame /nonexistent/a.png: folder '/nonexistent' does not exist"),
    (["ctl", "frame", "x.png", "--size", "big"], r"--size big"),
    (["ctl", "load", os.path.join(a.data, "malformed.xml")], r"malformed.xml:3:"),
    (["session", os.path.join(a.data, "unknown-plugin.xml")], r"unknown sensor plugin 'lidar'"),
    (["session", os.path.join(a.data, "scenarios/hole.xml")], r"the shape has a hole"),
    (["session", good, "--port-base", "70000"], r"--port-base: must be from 1 to 65532"),
    (["sweep", quick, "--units", "0"], r"--units: must be from 1 to 256"),
    (["sweep", quick, "--units", "-2"], r"--units"),
    (["sweep", os.path.join(docs, "sweep-bad-path.xml")], r"agents.cnt"),
    (["sweep", quick, "--resume", "--db", "nothing-here.sqlite"], r"--resume"),
    (["sweep", quick, "--dry-run", "--db", "d.sqlite"], r"--dry-run: goes with --slurm"),
    (["sweep", quick, "--slurm", "--ce", "corbaloc::127.0.0.1:1/Engine", "--db", "d.sqlite"], r"--slurm: starts its own engine"),
    (["sweep", quick, "--slurm", "--time", "1-", "--db", "d.sqlite"], r"--time 1-: expected a Slurm time limit"),
    (["sweep", quick, "--slurm", "--time", "99999999999999999999", "--db", "d.sqlite"], r"--time"),
    (["bench", "frames", "--agents", "0"], r"--agents: must be from 1 to 100000"),
    (["bench", "frames", "--frames", "-1"], r"--frames: must be at least 1"),
    (["unit", "--bogus"], r"--bogus"),
    # Schema-valid values that once crashed the simulator (exit 139) or ran meaninglessly.
    (["run", good, "--set", "agents.sensor[obstacle].phase=1e16"], r"parameter 'phase' must be <= 360, got 1e16"),
    (["run", good, "--set", "world.wall-margin=1e300"], r"parameter 'wall-margin' must be <="),
    (["run", good, "--set", "world.wall-margin=30"], r"wall-margin 30 leaves no room"),
    (["run", good, "--set", "run.timestep=1e40"], r"--set run.timestep=1e40: attribute 'timestep' of <run> must be at most 0.25"),
    (["run", good, "--set", "run.timestep=1e6"], r"timestep.*at most 0.25"),
    (["run", good, "--set", "run.timestep=1e-9"], r"timestep.*at least 0.0001"),
    (["run", good, "--set", "agents.size=1e20"], r"attribute 'size' of <agents> must be at most 1000"),
    (["run", good, "--set", "world.placement=uniform", "--set", "agents.size=100"], r"agents of size 100 do not fit this world"),
    (["run", good, "--set", "agents.size=100"], r"placement=\"2008\" places within \+-20\.5 ft of the seed: the arena must be at least"),
    (["run", good, "--set", "agents.mass=1e300"], r"mass"),
    (["run", good, "--set", "agents.controller.speed=1e308"], r"parameter 'speed' must be <="),
    (["run", good, "--set", "agents.controller.speed=1e6"], r"parameter 'speed' 1e\+06 ft/s moves an agent .* more than half its size"),
    (["run", good, "--set", "agents.sensor[block].range=1e300"], r"range"),
    # Outputs over a user's own file: refused unless --overwrite.
    (["run", good, "--frames-max", "5", "--placements", "results.csv"], r"--placements results.csv: exists and was not written by VES; add --overwrite"),
    (["run", good, "--frames-max", "5", "--trace", "results.csv"], r"--trace results.csv: exists and was not written by VES"),
    (["run", good, "--frames-max", "5", "--snapshot", "results.csv"], r"--snapshot results.csv: exists and was not written by VES"),
    (["run", good, "--frames-max", "5", "--record", "results.csv"], r"--record results.csv: exists and was not written by VES"),
    (["run", good, "--frames-max", "5", "--record", "/dev/null"], r"--record /dev/null: is a device; this output needs a regular file"),
    (["ctl", "save", "results.csv"], r"save results.csv: exists and was not written by VES"),
    (["ctl", "frame", "results.csv"], r"frame results.csv: exists and was not written by VES"),
]
# Hardening III's values and outputs (its scripts: hostile_python).
foraging = open(os.path.join(a.source, "xml/scenarios/foraging.xml")).read()


def forage(name, old, new):
    assert old in foraging, old
    return doc(name, foraging.replace(old, new, 1))


lights = "".join(f'  <light x="-2" y="{(i % 300) / 100 - 1.5}" z="1" intensity="3" colour="yellow"/>\n' for i in range(1001))
HARDENING_III = [
    (variant("count-wraps.xml", '<agents count="24"', '<agents count="4294967297"'), r"count"),
    (forage("energy-item.xml", 'energy-per-item="1000"', 'energy-per-item="4000000000000000000"'), r"energy-per-item"),
    (forage("energy-walk.xml", 'energy-per-walking-robot="1"', 'energy-per-walking-robot="10000000000000000000"'), r"energy-per-walking-robot"),
    (forage("rab-huge.xml", "    <place region=", '    <sensor label="rab" plugin="range-and-bearing" max-packets="4096" message-size="1024"/>\n    <place region='),
     r"max-packets x message-size"),
    (forage("lights-1001.xml", "  <agents ", lights + "  <agents "), r"at most 1000 lights"),
    (forage("items-million.xml", 'items="15"', 'items="1000000"'), r"items"),
]
for path, pattern in HARDENING_III:
    CASES.append((["run", path, "--frames-max", "3"], pattern))
    CASES.append((["validate", path], pattern))
CASES += [
    (["run", good, "--set", "agents.count=4294967297"], r"count"),
    (["run", good, "--frames-max", "3", "--series", "x.csv", "--trace", "x.csv"], r"x.csv"),
    (["run", good, "--frames-max", "3", "--trace", "x.csv", "--placements", "x.csv"], r"x.csv"),
    (["run", good, "--frames-max", "3", "--series", "results.csv"], r"results.csv: exists and was not written by VES"),
    (["ctl", "rate", "1e-12"], r"rate"),
    # Numbers as written, groups by their names (issue: Hardening III, point 15).
    (["run", forage("arena-4000.xml", 'arena-width="3.9" arena-depth="3.9"', 'arena-width="4000" arena-depth="4000"')],
     r"an arena of 4000 x 4000 m with grid-cell 0\.25 needs 256032001 ray-grid cells; at most 16777216 \(raise grid-cell\)"),
    (["run", good, "--set", "agents[x].count=3"], r'no <agents name="x">'),
]
for path, pattern in DOCUMENTS:
    CASES.append((["validate", path], pattern))
for path in [big_name, os.path.join(docs, "deep-nesting.xml"), os.path.join(docs, "agents-billion.xml"),
             os.path.join(docs, "arena-huge.xml")]:
    CASES.append((["run", path], r": "))


def snapshot(root):
    """Every file and folder under root with its type, size and content hash."""
    seen = {}
    for d, dirs, files in os.walk(root):
        for n in dirs:
            seen[os.path.relpath(os.path.join(d, n), root)] = "dir"
        for n in files:
            p = os.path.join(d, n)
            st = os.lstat(p)
            if stat.S_ISFIFO(st.st_mode):
                seen[os.path.relpath(p, root)] = "fifo"
                continue
            with open(p, "rb") as f:
                seen[os.path.relpath(p, root)] = (st.st_size, hashlib.sha1(f.read()).hexdigest())
    return seen


env = dict(os.environ)
env.pop("DISPLAY", None)
env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{free_port_base(1)}/Conductor"  # nobody there
before = snapshot(work)
checks.check(len(CASES) >= 50, f"at least 50 hostile cases ({len(CASES)})")
print(f"hostile_inputs: {len(CASES)} command lines ({len(DOCUMENTS)} bad documents among them)", flush=True)
for argv, pattern in CASES:
    shown = " ".join(x if len(x) < 60 else x[:40] + "..." for x in argv)
    try:
        r = subprocess.run([a.ves, *argv], cwd=work, capture_output=True, text=True, timeout=120, env=env,
                           errors="replace")
    except subprocess.TimeoutExpired:
        checks.check(False, f"ves {shown}: answered within 120 s")
        continue
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2, f"ves {shown}: exit {r.returncode} (stderr {r.stderr[:300]!r})")
    checks.check(len(lines) == 1 and lines[0].startswith("ves: ") and len(lines[0]) < 2000,
                 f"ves {shown}: one short line: {[l[:200] for l in lines]}")
    checks.check(bool(lines) and re.search(pattern, lines[0]) is not None, f"ves {shown}: {lines[:1]} !~ {pattern}")
    after = snapshot(work)
    checks.check(after == before, f"ves {shown}: files changed: "
                 f"{sorted(set(after.items()) ^ set(before.items()))[:5]}")
    before = after

# A document near the size limit (3 MB of '>' that VES writes back as 12 MB of
# '&gt;') still takes --threads and --frames-max: an edit is not held to the
# limit on what comes in.
near_limit = re.sub(r"<description>.*?</description>", "<description>" + ">" * 3_000_000 + "</description>",
                    open(os.path.join(a.source, "xml/scenarios/diffusion-100.xml")).read(), flags=re.S)
path = doc("near-limit.xml", near_limit)
r = subprocess.run([a.ves, "run", path, "--threads", "1", "--frames-max", "3"], cwd=work, capture_output=True, text=True, env=env)
checks.check(r.returncode == 0 and "3 frames" in r.stdout, f"a document near the limit takes --threads and --frames-max: {r.stdout.strip()} {r.stderr.strip()[:300]}")

# What a new user types first.
r = subprocess.run([a.ves, "--version"], capture_output=True, text=True, env=env)
checks.check(r.returncode == 0 and re.fullmatch(r"ves \d+\.\d+\.\d+\n", r.stdout) is not None, f"ves --version: {r.stdout!r}")
r = subprocess.run([a.ves, "unit", "--help"], capture_output=True, text=True, env=env)
checks.check(r.returncode == 0 and all(o in r.stdout for o in ("--ce", "--listen", "--name", "--time-limit")),
             f"ves unit --help lists the unit's options: {r.stdout}")

# The same large hostile documents against a live conductor: refused with one
# line, and the session keeps serving after each.
base = free_port_base(3)
env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{base}/Conductor"
log = tempfile.TemporaryFile("w+")
session, info = start_session(a.ves, scenario, env, base, stderr=log)
pids = [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]


def ctl(*argv):
    return subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=120, env=env, cwd=work,
                          errors="replace")


checks.check(ctl("step", "7").stdout.strip() == "frame 7", "the session steps")
for path, _ in DOCUMENTS:
    if os.path.getsize(path) > (2 << 20):
        continue  # beyond omniORB's message limit: refused by the client's ORB, never sent
    for verb in (["raw"], ["load", "--no-check"], ["submit"]):
        r = ctl(*verb, path)
        lines = r.stderr.strip().splitlines()
        name = f"ctl {' '.join(verb)} {os.path.basename(path)}"
        if os.path.basename(path) == "good.xml":
            continue
        checks.check(r.returncode == 2 and len(lines) == 1 and len(lines[0]) < 2000,
                     f"{name}: exit 2 and one line: {r.returncode} {[l[:200] for l in lines]}")
    s = ctl("state")
    checks.check(s.returncode == 0 and 'frame="7"' in s.stdout, f"after {os.path.basename(path)}: the session serves, "
                 f"world untouched: {s.returncode} {s.stderr[:200]}")
for argv in [["set", "a" * 100_000 + ".b", "1"], ["set", "agents.count", "9" * 100_000], ["set", "agents.count", "-1"],
             ["frame", "x.png", "--camera", "follow:99"], ["frame", "x.png", "--size", "100000x100000"],
             ["frame", "x.png", "--camera", "follow:" + "9" * 400]]:
    r = ctl(*argv)
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2 and len(lines) == 1 and len(lines[0]) < 2000,
                 f"ctl {argv[0]} hostile: exit 2, one line: {r.returncode} {[l[:200] for l in lines]}")
    checks.check(ctl("state").returncode == 0, f"after ctl {argv[0]}: the session serves")
checks.check(not os.path.exists(os.path.join(work, "x.png")), "no frame written for refused requests")
checks.check(not any(process_gone(p) for p in pids), "all four servers still running")

# ves ctl shutdown after those: every server stops, and none dies noisily.
r = ctl("shutdown")
left = wait_gone(pids)
checks.check(r.returncode == 0 and not left, f"ctl shutdown stops all four servers ({left})")
session.wait(timeout=60)
log.seek(0)
err = log.read()
checks.check("terminate called" not in err and "BAD_INV_ORDER" not in err, f"no C++ terminate in the session's output: {err[-300:]!r}")


def fresh_session():
    base = free_port_base(3)
    env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{base}/Conductor"
    proc, info = start_session(a.ves, scenario, env, base)
    return proc, [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]


# ves ctl shutdown stops all four itself: here the session's own process is
# frozen, so it cannot stop them.
session, pids = fresh_session()
session.send_signal(signal.SIGSTOP)
r = ctl("shutdown")
left = wait_gone(pids)
checks.check(r.returncode == 0 and not left, f"ctl shutdown stops conductor, explorer, engine and unit by itself ({left})")
session.send_signal(signal.SIGCONT)
session.wait(timeout=60)
for p in left:
    os.kill(p, signal.SIGKILL)

# A session killed with SIGKILL takes its servers with it.
session, pids = fresh_session()
session.send_signal(signal.SIGKILL)
session.wait()
left = wait_gone(pids)
checks.check(not left, f"kill -9 of ves session: no server left running ({left})")
for p in left:
    os.kill(p, signal.SIGKILL)
shutil.rmtree(work)
checks.done()
