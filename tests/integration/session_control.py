"""A live session: real ves-explorer and ves-conductor processes on free loopback
ports, driven with ves ctl. The full control cycle; step N advances exactly N
frames; a session's placements equal an in-process ves run; frame returns a PNG of
the requested size showing the world; hostile requests are refused while the
servers keep serving; a SIGKILLed listener does not disturb the session; a killed
explorer gives a clear error, and a restarted one lets the session continue;
8 clients x 1,000 mixed calls without an error."""
import csv
import os
import random
import signal
import socket
import struct
import subprocess
import tempfile
import time
import zlib

from common import free_port_base, png_pixels, process_gone, read_until, wait_gone, Checks, args, run

a = args()
checks = Checks("session_control")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
bindir = os.path.dirname(a.ves)
tmp = tempfile.mkdtemp(prefix="ves-session-")


def free_base():
    return free_port_base(3)


base = free_base()
conductor = f"corbaloc::127.0.0.1:{base}/Conductor"
env = dict(os.environ, VES_CONDUCTOR=conductor)
env.pop("DISPLAY", None)
session = subprocess.Popen([a.ves, "session", scenario, "--port-base", str(base)], stdout=subprocess.PIPE, text=True, env=env)
lines = read_until(session, "session ready")
info = dict(l.split(" ", 1) for l in lines if " " in l)
checks.check(info.get("conductor") == conductor and info.get("explorer") == f"corbaloc::127.0.0.1:{base + 1}/Explorer",
             f"addresses on 127.0.0.1: {lines}")


def ctl(*argv, timeout=120):
    return subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=timeout, env=env)


def state_frame():
    r = ctl("state")
    return int(r.stdout.split('frame="')[1].split('"')[0]) if r.returncode == 0 else None


try:
    # The full cycle, and exact steps.
    checks.check(ctl("load", scenario).returncode == 0, "load")
    checks.check(ctl("step", "37").stdout.strip() == "frame 37", "step 37 -> frame 37")
    checks.check(ctl("step", "37").stdout.strip() == "frame 74", "step 37 again -> frame 74")
    checks.check(state_frame() == 74, "state says frame 74")
    # The conductor answers state() of a paused world itself: it must never be stale.
    checks.check(state_frame() == 74 and ctl("step", "3").returncode == 0 and state_frame() == 77,
                 "a kept state is dropped by the next step")
    checks.check(ctl("set", "agents.count", "5").returncode == 0 and state_frame() == 0 and
                 ctl("state").stdout.count("<agent ") == 5, "and by a set (back to frame 0 with 5 agents)")
    checks.check(ctl("set", "agents.count", "24").returncode == 0 and ctl("step", "74").returncode == 0 and
                 state_frame() == 74, "back as it was")
    # A pace: the running world's simulated time at real time x RATE.
    checks.check(ctl("reset").returncode == 0 and ctl("start", "--rate", "1").returncode == 0, "start --rate 1")
    t0, f0 = time.monotonic(), state_frame()
    time.sleep(1.5)  # the interval the pace is measured over
    f1, t1 = state_frame(), time.monotonic()
    per_second = (f1 - f0) / (t1 - t0)
    checks.check(30 <= per_second <= 75, f"at real time the world runs about 60 frames a second: {per_second:.1f}")
    checks.check(ctl("rate", "4").returncode == 0, "rate 4")
    t0, f0 = time.monotonic(), state_frame()
    time.sleep(1.0)
    per_second = (state_frame() - f0) / (time.monotonic() - t0)
    checks.check(150 <= per_second <= 300, f"at 4x real time about 240 frames a second: {per_second:.1f}")
    checks.check(ctl("step", "30").stdout.strip().startswith("frame "), "a step while paced (it pauses the world, as ever)")
    checks.check(ctl("start", "--rate", "unlimited").returncode == 0, "start --rate unlimited")
    r = ctl("wait-complete", "--timeout", "60")
    checks.check(r.returncode == 0, f"unpaced, the run completes at once: {r.stdout} {r.stderr}")
    for bad in ("-1", "fast", "2e6"):
        r = ctl("rate", bad)
        checks.check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "rate" in r.stderr, f"rate {bad} refused: {r.stderr.strip()}")
    raw = os.path.join(tmp, "rate.xml")
    with open(raw, "w") as f:
        f.write('<command name="rate"><data name="rate"><double>1e9</double></data></command>')
    r = ctl("raw", raw)
    checks.check(r.returncode == 2 and "rate must be" in r.stderr, f"the explorer refuses a rate of 1e9 too: {r.stderr.strip()}")
    checks.check(ctl("set", "agents.count", "24").returncode == 0 and ctl("step", "74").returncode == 0, "back to frame 74")
    png = os.path.join(tmp, "f.png")
    r = ctl("frame", png, "--camera", "top", "--size", "320x200")
    checks.check(r.returncode == 0 and os.path.exists(png), f"frame: {r.stderr}")
    if os.path.exists(png):
        w, h, rows = png_pixels(open(png, "rb").read())
        checks.check((w, h) == (320, 200), f"PNG is 320x200: {w}x{h}")
        # Agents are the only saturated colour (each in its mode's) in a plain top view.
        reds = sum(1 for row in rows for i in range(0, len(row), 4) if max(row[i:i + 3]) - min(row[i:i + 3]) > 50)
        darks = sum(1 for row in rows for i in range(0, len(row), 4) if max(row[i:i + 3]) < 70)
        checks.check(reds > 24 and darks > 4, f"the picture shows agents ({reds} coloured px) and the seed ({darks} dark px)")

    # Placements of the session equal an in-process run with the same seed.
    checks.check(ctl("reset").returncode == 0 and state_frame() == 0, "reset to frame 0")
    watcher = subprocess.Popen([a.ves, "ctl", "watch", "--until", "completed"], stdout=subprocess.PIPE, text=True, env=env)
    read_until(watcher, "watching")
    checks.check(ctl("start").returncode == 0, "start")
    r = ctl("wait-complete", "--timeout", "120")
    checks.check(r.returncode == 0, f"wait-complete: {r.stdout} {r.stderr}")
    events = watcher.communicate(timeout=60)[0].strip().splitlines()
    attached = []
    for e in events:
        if e.startswith("attach "):
            parts = dict(p.split("=") for p in e.split()[2:])
            attached.append((int(e.split()[1]), int(parts["agent"]), int(parts["cell-x"]), int(parts["cell-y"])))
    # The live run is the in-process run: same placements, same frames.
    local = os.path.join(tmp, "local.csv")
    run(a.ves, "run", scenario, "--placements", local)
    with open(local) as f:
        expected = [(int(x["frame"]), int(x["agent"]), int(x["cell_x"]), int(x["cell_y"])) for x in csv.DictReader(f)]
    checks.check(len(expected) == 24 and attached == expected,
                 f"session placements equal ves run: {len(attached)} events; first difference "
                 f"{next(((i, x, y) for i, (x, y) in enumerate(zip(attached, expected)) if x != y), None)}")
    # And, checked independently, every placement is a valid one.
    from common import png_pixels, check_build_order, read_shape
    shape = read_shape(os.path.join(a.source, "share/shapes/diamond-3.shape"))
    filled, problems = check_build_order(shape, [(f, ag, 0, x, y) for (f, ag, x, y) in attached])
    checks.check(len(attached) == 24 and filled == shape and not problems, f"the session built the shape correctly: {problems[:3]}")
    checks.check(bool(attached) and r.stdout.strip() == f"completed at frame {attached[-1][0]}", f"completion at the last attach: {r.stdout}")
    checks.check(events and events[-1].startswith("completed "), "the watcher saw the completion event")
    # Stepping a run that has ended says so and fails, as ves run does.
    after = ctl("step", "50")
    checks.check(after.returncode == 1 and "the run has ended" in after.stderr and bool(attached) and
                 after.stdout.strip() == f"frame {attached[-1][0]}",
                 f"step after completion: exit {after.returncode}, {after.stdout!r} {after.stderr!r}")

    # A subscribed client killed with SIGKILL does not disturb the session.
    dead = subprocess.Popen([a.ves, "ctl", "watch"], stdout=subprocess.PIPE, text=True, env=env)
    read_until(dead, "watching")
    dead.send_signal(signal.SIGKILL)
    dead.wait()
    ctl("reset")
    t0 = time.monotonic()
    for _ in range(3):
        checks.check(ctl("step", "400").returncode == 0, "stepping past progress events with a dead listener")
    checks.check(state_frame() == 1200, "frame 1200 after three steps of 400 (the case completes at 1,745)")
    checks.check(time.monotonic() - t0 < 60, "no stall")

    # Hostile requests are refused; the servers keep serving.
    import re
    bad = os.path.join(tmp, "bad.xml")
    hostile = [
        # A refused load names the file it came from (the explorer's own check, --no-check).
        ("malformed", "<scenario name='x'><run>\n</scenario>", re.escape(bad) + r":2:"),
        ("oversize", "<scenario name='x'>" + " " * (9 << 20) + "</scenario>", "over the limit"),
        ("entity bomb", '<?xml version="1.0"?>\n<!DOCTYPE s [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;&a;">]>\n<scenario name="&b;"/>', "DOCTYPE"),
        ("plugin as path", open(scenario).read().replace('plugin="builder"', 'plugin="/tmp/evil.so"'), "attribute 'plugin' of <controller>"),
    ]
    for what, text, pattern in hostile:
        with open(bad, "w") as f:
            f.write(text)
        r = ctl("load", "--no-check", bad)
        checks.check(r.returncode == 2 and re.search(pattern, r.stderr) is not None, f"{what} refused: {r.returncode} {r.stderr[:200]}")
        checks.check(state_frame() == 1200, f"{what}: the world is untouched and the servers serve")
    cmd = os.path.join(tmp, "cmd.xml")
    with open(cmd, "w") as f:
        f.write('<command name="teleport"/>')
    r = ctl("raw", cmd)
    checks.check(r.returncode == 2 and "unknown command 'teleport'; known: load, pause, rate, reset, set, start, state, step" in r.stderr, f"unknown command: {r.stderr}")
    with open(cmd, "w") as f:
        f.write('<command name="step"><data name="frames"><integer>5</integer></data></command>')
    r = ctl("raw", cmd)
    checks.check(r.returncode == 0 and 'frame="1205"' in r.stdout, "a valid raw command answers a state document")
    with open(cmd, "w") as f:
        f.write('<command name="step"><data name="frames"><integer>five</integer></data></command>')
    r = ctl("raw", cmd)
    checks.check(r.returncode == 2 and "command request:1:" in r.stderr, f"a schema-invalid command names line and column: {r.stderr}")

    # 8 clients x 1000 mixed calls, zero errors (and the figures).
    r = subprocess.run([a.ves, "bench", "ctl", "--clients", "8", "--calls", "1000"], capture_output=True, text=True, timeout=600, env=env)
    print(r.stdout.strip())
    checks.check(r.returncode == 0 and r.stdout.count("errors 0") == 2, f"8 x 1000 calls without an error: {r.stdout} {r.stderr}")
    checks.check("state(), paused world (the conductor's cached copy)" in r.stdout and
                 "state(), running world (forwarded to the explorer)" in r.stdout and
                 "step(1), paused world (the explorer steps one frame)" in r.stdout,
                 "bench ctl says what each line measures, a running world's state() among them")

    # The session's engine and unit: a sweep submitted through the conductor runs to the end.
    checks.check(info.get("engine") == f"corbaloc::127.0.0.1:{base + 2}/Engine" and "unit-pid" in info,
                 f"the session started an engine and a unit: {lines}")
    sweep_file = os.path.join(tmp, "small-sweep.xml")
    with open(sweep_file, "w") as f:
        f.write(f'<sweep name="small" scenario="{scenario}" repetitions="2" database="{tmp}/small.sqlite">'
                '<axis path="agents.count"><value>3</value><value>6</value></axis></sweep>')
    r = ctl("submit", sweep_file)
    checks.check(r.returncode == 0 and len(r.stdout.strip()) == 16, f"submit answers the sweep id: {r.stdout} {r.stderr}")
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        jobs = ctl("jobs").stdout
        if 'state="done"' in jobs:
            break
        time.sleep(0.2)  # polling the engine's progress, not standing in for it
    checks.check('state="done"' in jobs and 'total="4"' in jobs and 'done="4"' in jobs and 'units="1"' in jobs,
                 f"the sweep finished on the session's unit: {jobs}")
    import sqlite3
    rows = sqlite3.connect(os.path.join(tmp, "small.sqlite")).execute("SELECT COUNT(*), SUM(completed) FROM runs").fetchone()
    checks.check(rows == (4, 4), f"4 runs committed: {rows}")

    # Killing the explorer: the session starts another on the same port, and
    # the conductor brings it up to date (the scenario, back at frame 0).
    dead = int(info["explorer-pid"])
    os.kill(dead, signal.SIGKILL)
    restarted = read_until(session, "explorer-restarted-pid", timeout=60)
    new_pid = int(restarted[-1].split()[1])
    checks.check(new_pid != dead and not process_gone(new_pid), "the session restarted the explorer")
    r = ctl("state")
    checks.check(r.returncode == 0 and 'scenario="thesis-testcase"' in r.stdout and 'frame="0"' in r.stdout,
                 f"the restarted explorer has the session's scenario: {r.stdout[:200]} {r.stderr}")
    checks.check(ctl("step", "10").stdout.strip() == "frame 10", "and steps on")

    checks.check(ctl("shutdown").returncode == 0, "shutdown")
    out = session.communicate(timeout=60)[0]
    checks.check(session.returncode == 0 and "session stopped" in out, f"the session stops: {session.returncode} {out}")
    # Servers ended by the shutdown are not taken for deaths: nothing is started again.
    checks.check("restarted-pid" not in out, f"no server is restarted while the session shuts down: {out}")
    checks.check(not wait_gone([new_pid]), "the restarted explorer was shut down too")
finally:
    for p in [session] + [x for x in [locals().get("explorer"), locals().get("watcher")] if x]:
        if p.poll() is None:
            p.kill()
    for key in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid"):  # never leave servers behind, whatever failed
        try:
            os.kill(int(info[key]), signal.SIGKILL)
        except (KeyError, ProcessLookupError, ValueError):
            pass
checks.done()
