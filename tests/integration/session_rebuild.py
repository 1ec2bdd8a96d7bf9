"""A session's pictures follow its world: after `ves ctl set agents.count 2`
(a rebuilt world), `ves ctl frame` draws 2 agents, not the 24 of the world
before (the explorer's scene once kept the old boxes and the old plugins'
visual hooks). Agents are counted as blobs of colour in the top view."""
import os
import tempfile

from common import Checks, args, free_port_base, png_pixels, start_session, wait_gone
import subprocess

a = args()
checks = Checks("session_rebuild")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
tmp = tempfile.mkdtemp(prefix="ves-rebuild-")
base = free_port_base(3)
env = dict(os.environ, VES_CONDUCTOR=f"corbaloc::127.0.0.1:{base}/Conductor")
env.pop("DISPLAY", None)
session, info = start_session(a.ves, scenario, env, base)


def ctl(*argv):
    return subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=120, env=env)


def red_blobs(png):
    """Connected groups of agent pixels: agents are the only saturated colour
    in a top view without overlays (each in its mode's colour)."""
    w, h, rows = png_pixels(open(png, "rb").read())
    red = {(x, y) for y in range(h) for x in range(w)
           if max(rows[y][4 * x:4 * x + 3]) - min(rows[y][4 * x:4 * x + 3]) > 50}
    blobs, seen = 0, set()
    for p in red:
        if p in seen:
            continue
        blobs += 1
        stack = [p]
        seen.add(p)
        while stack:
            x, y = stack.pop()
            for q in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if q in red and q not in seen:
                    seen.add(q)
                    stack.append(q)
    return blobs


try:
    counts = []
    for step, agents in [("24 agents", None), ("2 agents", "2"), ("5 agents", "5"), ("after reset", "reset")]:
        if agents == "reset":
            checks.check(ctl("reset").returncode == 0, "reset")
        elif agents:
            r = ctl("set", "agents.count", agents)
            checks.check(r.returncode == 0, f"set agents.count {agents}: {r.stderr}")
        png = os.path.join(tmp, f"{len(counts)}.png")
        r = ctl("frame", png, "--size", "640x640")
        checks.check(r.returncode == 0, f"frame with {step}: {r.stderr}")
        counts.append(red_blobs(png) if r.returncode == 0 else -1)
    checks.check(counts[0] >= 20, f"the 24-agent world shows about 24 agents: {counts[0]}")
    checks.check(counts[1:] == [2, 5, 5], f"rebuilt worlds show their own agents (2, 5, 5): {counts[1:]}")
    checks.check(ctl("shutdown").returncode == 0, "shutdown")
    session.wait(timeout=60)
finally:
    pids = [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]
    for p in wait_gone(pids, timeout=10):
        os.kill(p, 9)
checks.done()
