"""The plugin SDK as a user meets it: install VES into a temporary prefix, build each
example out of tree with only -DCMAKE_PREFIX_PATH, run each example's scenario with
the installed ves and check the effect its README claims; a plugin built for another
ABI is refused naming both versions; the authoring guide, followed literally in a
clean folder, gives a working plugin; the installed tree still works once moved."""
import json
import os
import re
import shutil
import subprocess
import tempfile

from common import Checks, args, check_build_order, read_placements, read_shape

a = args()
checks = Checks("sdk")
work = tempfile.mkdtemp(prefix="ves-sdk-")
prefix = os.path.join(work, "prefix")
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "VES_PLUGIN_PATH", "VES_SCHEMA_DIR")}


def sh(cmd, cwd=None, extra=None, timeout=600):
    e = dict(env)
    e.update(extra or {})
    return subprocess.run(cmd, cwd=cwd, env=e, capture_output=True, text=True, timeout=timeout,
                          shell=isinstance(cmd, str), executable="/bin/bash" if isinstance(cmd, str) else None)


r = sh(["cmake", "--install", a.build, "--prefix", prefix])
checks.check(r.returncode == 0, f"cmake --install: {r.stderr[-500:]}")
ves = os.path.join(prefix, "bin", "ves")
for f in ["bin/ves", "lib/libves_plugin.so", "lib/ves/plugins/ves-sensors.so", "include/ves/plugin/register.h",
          "include/ves/construction/perimeter_follower.h", "lib/cmake/VES/VESConfig.cmake", "share/ves/schema/ves.xsd",
          "share/ves/shapes/diamond-3.shape", "share/ves/scenarios/thesis-testcase.xml", "share/ves/doc/plugin-authoring.md",
          "share/ves/idl/ves.idl", "share/ves/doc/corba-clients.md"]:
    checks.check(os.path.exists(os.path.join(prefix, f)), f"installed {f}")
# The installed IDL is complete: omniidl makes a client's C++ stubs from it alone.
stubs = os.path.join(work, "stubs")
os.makedirs(stubs)
r = sh(["omniidl", "-bcxx", "-C", stubs, os.path.join(prefix, "share/ves/idl/ves.idl")])
checks.check(r.returncode == 0 and os.path.exists(os.path.join(stubs, "ves.hh")) and "class Conductor" in open(os.path.join(stubs, "ves.hh")).read(),
             f"omniidl generates stubs from the installed IDL: {r.stderr[-300:]}")


def build(src, out, flags=()):
    r = sh(["cmake", "-S", src, "-B", out, f"-DCMAKE_PREFIX_PATH={prefix}", *flags])
    if r.returncode == 0:
        r = sh(["cmake", "--build", out])
    checks.check(r.returncode == 0, f"build {src}: {(r.stdout + r.stderr)[-800:]}")
    return r.returncode == 0


examples = os.path.join(prefix, "share/ves/examples/plugins")
for name in ("nearest-block", "compact-builder"):
    src = os.path.join(examples, name)
    lines = open(os.path.join(src, "CMakeLists.txt")).read().strip().splitlines()
    cpp = [f for f in os.listdir(src) if f.endswith(".cpp")]
    checks.check(len(lines) <= 10, f"{name}: CMakeLists.txt has {len(lines)} lines")
    checks.check(len(cpp) == 1 and len(open(os.path.join(src, cpp[0])).read().splitlines()) <= 90, f"{name}: one small .cpp")
    checks.check(build(src, os.path.join(work, name)), f"{name} builds out of tree")


def run(scenario, plugin_dir, *extra):
    return sh([ves, "run", scenario, "--json", *extra], extra={"VES_PLUGIN_PATH": plugin_dir})


nb = os.path.join(examples, "nearest-block", "nearest-block.xml")
r = run(nb, os.path.join(work, "nearest-block"))
checks.check(r.returncode == 0 and json.loads(r.stdout)["completed"], f"nearest-block radius 70 completes: {r.stdout} {r.stderr}")
r = run(nb, os.path.join(work, "nearest-block"), "--set", "agents.sensor[block].radius=0", "--frames-max", "5000")
checks.check(r.returncode == 0 and json.loads(r.stdout)["blocks_placed"] == 0, f"nearest-block radius 0 finds nothing: {r.stdout}")

cb = os.path.join(examples, "compact-builder", "compact-builder.xml")
shape = read_shape(os.path.join(prefix, "share/ves/shapes/diamond-3.shape"))
for seed in (1, 2, 3):
    out = os.path.join(work, f"cb-{seed}.csv")
    r = run(cb, os.path.join(work, "compact-builder"), "--seed", str(seed), "--placements", out)
    ok = r.returncode == 0 and json.loads(r.stdout)["completed"]
    checks.check(ok, f"compact-builder seed {seed} completes: {r.stdout} {r.stderr}")
    if ok:
        filled, problems = check_build_order(shape, read_placements(out))
        checks.check(filled == shape and not problems, f"compact-builder seed {seed}: {problems[:3]}")

# Every plugin built is installed: the installed diffusion and camera scenarios run.
for name in ("diffusion-100.xml", "thesis-camera.xml"):
    r = sh([ves, "run", os.path.join(prefix, "share/ves/scenarios", name), "--frames-max", "30", "--json"])
    checks.check(r.returncode == 0 and json.loads(r.stdout or "{}").get("frames") == 30, f"installed {name} runs: {r.stderr[-300:]}")
# A build tree's plugins ahead of the installed ones: the first folder's are taken, with a note.
build_plugins = os.path.join(a.build, "lib", "ves", "plugins")
r = sh([ves, "plugins"], extra={"VES_PLUGIN_PATH": build_plugins})
notes = [l for l in r.stderr.splitlines() if l.startswith("ves: note: ")]
checks.check(r.returncode == 0 and notes and all("found first" in l and build_plugins in l for l in notes) and "duplicate" not in r.stderr,
             f"VES_PLUGIN_PATH at a build tree: taken first, one note a module: {r.returncode} {r.stderr[-400:]}")
# A module that is a symbolic link loads from its target.
linked = os.path.join(work, "linked")
os.makedirs(linked)
os.symlink(os.path.join(work, "nearest-block", "ves-nearest-block.so"), os.path.join(linked, "ves-nearest-block.so"))
r = sh([ves, "plugins", "nearest-block"], extra={"VES_PLUGIN_PATH": linked})
checks.check(r.returncode == 0 and "nearest-block" in r.stdout, f"a symlinked module loads: {r.stderr}")
# An unknown plugin's error says where VES looked.
r = sh([ves, "run", nb, "--frames-max", "5"], extra={"VES_PLUGIN_PATH": linked + ":" + os.path.join(work, "nowhere")})
checks.check(r.returncode == 0, f"the linked module serves a scenario: {r.stderr}")
r = sh([ves, "run", nb, "--frames-max", "5"])
checks.check(r.returncode == 2 and "unknown sensor plugin 'nearest-block'" in r.stderr and
             f"plugin folders searched: {os.path.join(prefix, 'lib', 'ves', 'plugins')}" in r.stderr, f"unknown plugin names the folders: {r.stderr}")

# Another ABI: the same source, compiled as if for a different SDK.
abi = os.path.join(work, "wrong-abi")
if build(os.path.join(examples, "nearest-block"), abi, ["-DCMAKE_CXX_FLAGS=-DVES_PLUGIN_ABI=41"]):
    r = sh([ves, "plugins"], extra={"VES_PLUGIN_PATH": abi})
    checks.check(r.returncode == 1 and re.search(r"ves-nearest-block\.so: built for plugin ABI 41, but this VES uses ABI \d+; rebuild",
                                                 r.stderr) is not None, f"wrong ABI refused: {r.stderr}")

# The guide, followed literally.
guide = open(os.path.join(prefix, "share/ves/doc/plugin-authoring.md")).read()
folder = os.path.join(work, "guide")
os.makedirs(folder)
steps = re.findall(r"<!-- (file: (\S+)|run) -->\n```\w*\n(.*?)```", guide, re.S)
checks.check(len(steps) >= 6, f"guide has its steps ({len(steps)})")
script = ""
for kind, filename, body in steps:
    if filename:
        os.makedirs(os.path.dirname(os.path.join(folder, filename)), exist_ok=True)
        with open(os.path.join(folder, filename), "w") as f:
            f.write(body)
    else:
        script += body
r = sh("set -e\n" + script, cwd=folder, extra={"VES_PREFIX": prefix})
checks.check(r.returncode == 0, f"guide commands run: {(r.stdout + r.stderr)[-800:]}")
results = [json.loads(l) for l in r.stdout.splitlines() if l.startswith("{")]
checks.check(len(results) == 2, f"the guide's two runs printed JSON: {r.stdout[-400:]}")
if len(results) == 2:
    checks.check(results[0]["completed"], f"the guide's sensor scenario completes: {results[0]}")
    checks.check(results[1]["frames"] == 600 and results[1]["agents"] == 25, f"the guide's controller runs to its limit: {results[1]}")
    shy = results[1].get("metrics", {}).get("shy")
    checks.check(shy is not None and 0 <= shy <= 1 and "mean_displacement" in results[1]["metrics"],
                 f"the guide's controller's measure reaches --json beside the world's: {results[1].get('metrics')}")
trace = os.path.join(folder, "shy", "shy-trace.csv")
modes = {line.split(",")[4] for line in open(trace).read().splitlines()[1:]} if os.path.exists(trace) else set()
checks.check(modes == {"cruise", "shy"}, f"the guide's controller cruises and turns away: {modes}")
checks.check("sensor octo-sonar — Eight-ray sonar" in r.stdout, "ves plugins shows the guide's plugin")

# Installed binaries find plugins and schemas relative to the prefix, wherever it is.
moved = os.path.join(work, "moved-prefix")
shutil.move(prefix, moved)
r = sh([os.path.join(moved, "bin/ves"), "run", os.path.join(moved, "share/ves/scenarios/thesis-testcase.xml"), "--set",
        "agents.count=3", "--json"])
checks.check(r.returncode == 0 and json.loads(r.stdout)["completed"], f"moved prefix still runs: {r.stderr}")
x = sh([os.path.join(moved, "bin/ves"), "plugins", "--xml"])
checks.check(x.returncode == 0 and "<plugins abi=" in x.stdout and os.path.join(moved, "lib/ves/plugins") in x.stdout,
             "ves plugins --xml from the moved prefix")
shutil.rmtree(work, ignore_errors=True)
checks.done()
