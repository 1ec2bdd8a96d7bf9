#!/usr/bin/env python3
"""ves session --naming-start: an omniNames of the session's own (temporary log
folder, loopback only) in which every server registers; clients reach the
conductor by its corbaname; the name server and its folder go with the session."""
import os
import random
import signal
import socket
import subprocess
import time

from common import free_port_base, Checks, args

a = args()
checks = Checks("session_naming")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")


def free_base():
    return free_port_base(4)


base = free_base()
names = f"corbaname::127.0.0.1:{base + 3}"
env = dict(os.environ, VES_CONDUCTOR=f"{names}#Conductor")
env.pop("DISPLAY", None)
session = subprocess.Popen([a.ves, "session", scenario, "--port-base", str(base), "--naming-start"],
                           stdout=subprocess.PIPE, text=True, env=env)
lines = []
try:
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        line = session.stdout.readline()
        if not line:
            break
        lines.append(line.strip())
        if line.startswith("session ready"):
            break
    info = dict(l.split(" ", 1) for l in lines if " " in l)
    checks.check(info.get("naming") == names, f"the session started a name server: {lines}")
    for key in ("conductor", "explorer", "engine"):
        checks.check(info.get(key) == f"{names}#{key.capitalize()}", f"{key} registered by name: {info.get(key)}")
    logdir = None
    if "naming-pid" in info:
        cmdline = open(f"/proc/{info['naming-pid']}/cmdline").read().split("\0")
        logdir = cmdline[cmdline.index("-logdir") + 1] if "-logdir" in cmdline else None
        checks.check(logdir is not None and os.path.isdir(logdir), f"omniNames has a temporary log folder: {cmdline}")
    r = subprocess.run([a.ves, "ctl", "step", "25"], capture_output=True, text=True, timeout=60, env=env)
    checks.check(r.returncode == 0 and r.stdout.strip() == "frame 25", f"ves ctl reaches the conductor by name: {r.stdout} {r.stderr}")
    r = subprocess.run([a.ves, "ctl", "state"], capture_output=True, text=True, timeout=60, env=env)
    checks.check(r.returncode == 0 and 'frame="25"' in r.stdout, f"state by name: {r.stdout[:120]} {r.stderr}")
    # The name server listens on loopback only.
    out = subprocess.run(["ss", "-ltn"], capture_output=True, text=True).stdout
    checks.check(f"127.0.0.1:{base + 3}" in out and f"0.0.0.0:{base + 3}" not in out, "omniNames on 127.0.0.1 only")
    r = subprocess.run([a.ves, "ctl", "shutdown"], capture_output=True, text=True, timeout=60, env=env)
    out = session.communicate(timeout=60)[0]
    checks.check(session.returncode == 0 and "session stopped" in out, f"the session stops: {out}")
    if "naming-pid" in info:
        pid = int(info["naming-pid"])
        gone = not os.path.exists(f"/proc/{pid}") or open(f"/proc/{pid}/stat").read().split()[2] == "Z"
        checks.check(gone, "omniNames stopped with the session")
        checks.check(logdir is not None and not os.path.exists(logdir), "its log folder removed")
finally:
    if session.poll() is None:
        session.kill()
    for l in lines:
        if "-pid " in l:
            try:
                os.kill(int(l.split()[1]), signal.SIGKILL)
            except (ProcessLookupError, ValueError):
                pass
checks.done()
