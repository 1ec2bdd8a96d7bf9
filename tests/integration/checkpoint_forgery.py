"""Checkpoints are input (issue: Hardening II, points 2 and 8).

A checkpoint's digest is an unkeyed FNV-1a: anyone can change its kernel
state and recompute it. Forged states that once restored and then crashed the
next step, or wrapped the frame counter, are refused in one line; an agent
index too large for an int is refused, not `stoi`'d; and a world large enough
to need a checkpoint over the old 8 MiB limit is saved and restored."""
import base64
import os
import re
import struct
import subprocess
import tempfile

from common import Checks, args

a = args()
a.ves = os.path.abspath(a.ves)
checks = Checks("checkpoint_forgery")
scenario = os.path.join(os.path.abspath(a.source), "xml/scenarios/thesis-testcase.xml")
work = tempfile.mkdtemp(prefix="ves-forge-")
env = dict(os.environ)
env.pop("DISPLAY", None)


def ves(*argv):
    return subprocess.run([a.ves, *argv], cwd=work, capture_output=True, text=True, timeout=600, env=env)


def fnv1a(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


ENTITY = 9 * 8 + 1 + 4 * 4 + 1 + 4 + 4 + 1  # World::saveState's record of one entity
HEAD = 4 + 8 + 4                           # magic, frame, entity count


def forge(text, change_core=None, change_doc=None):
    m = re.search(r'<core encoding="base64" digest="(\d+)">([^<]*)</core>', text)
    core = bytearray(base64.b64decode(m.group(2)))
    if change_core:
        change_core(core)
    forged = f'<core encoding="base64" digest="{fnv1a(core)}">{base64.b64encode(bytes(core)).decode()}</core>'
    text = text[:m.start()] + forged + text[m.end():]
    return change_doc(text) if change_doc else text


def refused(name, text, pattern):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    r = ves("run", scenario, "--restore", path, "--frames-max", "300")
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2, f"{name}: refused with exit 2, not a crash ({r.returncode})")
    checks.check(len(lines) == 1 and lines[0].startswith("ves: ") and pattern in lines[0], f"{name}: one line with {pattern!r}: {lines}")


r = ves("run", scenario, "--frames-max", "300", "--checkpoint-every", "100", "--checkpoint", "cp")
saved = open(os.path.join(work, "cp", "checkpoint-000000100.xml")).read()
checks.check(r.returncode == 0, f"the checkpoint is written ({r.returncode} {r.stderr!r})")
count = struct.unpack_from("<I", base64.b64decode(re.search(r'digest="\d+">([^<]*)<', saved).group(1)), 12)[0]

# The digest recomputed for an unchanged state: it restores (the forger's method works).
r = ves("run", scenario, "--restore", os.path.join(work, "cp", "checkpoint-000000100.xml"), "--frames-max", "300")
checks.check(r.returncode == 0 and "300 frames" in r.stdout, f"an untouched checkpoint restores and runs on: {r.stdout!r} {r.stderr!r}")


def wide(core):  # the last entity (an agent, moving) a million feet wide
    struct.pack_into("<d", core, HEAD + (count - 1) * ENTITY + 3 * 8, 1e6)


def far(core):  # the last entity a million feet away
    struct.pack_into("<d", core, HEAD + (count - 1) * ENTITY, 1e9)


def late(core):  # a frame just short of wrapping
    struct.pack_into("<Q", core, 4, 2**64 - 10)


refused("wide.xml", forge(saved, wide), "of another size than this scenario builds")
refused("far.xml", forge(saved, far), "in an impossible place")
refused("late.xml", forge(saved, late, lambda t: t.replace('frame="100"', f'frame="{2**64 - 10}"', 1)),
        "beyond the scenario's frame limit")
refused("index.xml", saved.replace('<agent index="0"', '<agent index="99999999999999999999"', 1),
        "names agent '99999999999999999999', which does not exist")
refused("command.xml", re.sub(r'(<state of="agent" agent="0" part="actuator" label="drive">\s*<value key="vx">)[^<]*', r"\g<1>1e300",
                              saved, count=1), "agent 0's actuator 'drive': state value 'vx' is an impossible command")

# A world whose checkpoint is larger than the old 8 MiB limit: saved and restored.
# (700 agents need the uniform placement: the 2008 grid within 20.5 ft of the seed holds fewer.)
r = ves("run", scenario, "--set", "world.placement=uniform", "--set", "agents.count=700", "--frames-max", "20",
        "--checkpoint-every", "10", "--checkpoint", "big")
big = os.path.join(work, "big", "checkpoint-000000010.xml")
size = os.path.getsize(big) if os.path.exists(big) else 0
checks.check(size > (8 << 20), f"a 700-agent checkpoint is over 8 MiB ({size} bytes): {r.stderr[-200:]!r}")
r = ves("run", scenario, "--set", "world.placement=uniform", "--set", "agents.count=700", "--restore", big, "--frames-max", "20")
checks.check(r.returncode == 0 and "20 frames" in r.stdout, f"and it restores: {r.returncode} {r.stdout!r} {r.stderr[-300:]!r}")
subprocess.run(["rm", "-rf", work])
checks.done()
