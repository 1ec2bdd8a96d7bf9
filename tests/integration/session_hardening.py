"""A session survives what once locked or killed it (issue: Hardening II, points 2 to 4).

- Absurd values through `ctl set` are refused with one line; the explorer lives.
- One long step no longer locks the session: state answers while it runs,
  pause ends it, a client that goes away stops it, shutdown and SIGTERM end
  the servers within about a second.
- An explorer that dies is restarted with the world it last had, the
  conductor tells its listeners, and clients go on."""
import os
import signal
import subprocess
import time

from common import Checks, args, free_port_base, process_gone, read_until, start_session, wait_gone

a = args()
a.ves = os.path.abspath(a.ves)
checks = Checks("session_hardening")
scenario = os.path.join(os.path.abspath(a.source), "xml/scenarios/thesis-testcase.xml")
env = dict(os.environ)
env.pop("DISPLAY", None)


def ctl(*argv, timeout=30):
    try:
        return subprocess.run([a.ves, "ctl", *argv], capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired as e:
        return subprocess.CompletedProcess(e.cmd, -1, "", "timed out")


def frame():
    r = ctl("state", timeout=5)
    at = r.stdout.find(' frame="')
    return int(r.stdout[at + 8:r.stdout.index('"', at + 8)]) if r.returncode == 0 and at >= 0 else -1


def until(condition, seconds):
    """Polls an observable condition until it holds or the time is up."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return condition()


def background_step(frames):
    return subprocess.Popen([a.ves, "ctl", "step", str(frames)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)


def session():
    base = free_port_base(3)
    env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{base}/Conductor"
    proc, info = start_session(a.ves, scenario, env, base)
    return proc, info, [int(info[k]) for k in ("conductor-pid", "explorer-pid", "engine-pid", "unit-pid")]


proc, info, pids = session()
explorer = int(info["explorer-pid"])

# Absurd values: refused, and the explorer keeps serving.
for path, value in [("run.timestep", "1e40"), ("agents.sensor[obstacle].phase", "1e16"), ("world.wall-margin", "1e300"),
                    ("agents.size", "1e20"), ("agents.size", "100"), ("agents.controller.speed", "1e6")]:
    r = ctl("set", path, value)
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2 and len(lines) == 1 and lines[0].startswith("ves: "), f"set {path} {value}: refused in one line: {r.returncode} {lines}")
    s = ctl("step", "3")
    checks.check(s.returncode == 0 and not process_gone(explorer), f"set {path} {value}, step 3: the explorer lives ({s.returncode} {s.stderr.strip()})")

# A long step with agents standing still: state answers, pause ends it.
checks.check(ctl("set", "agents.controller.speed", "0").returncode == 0, "speed 0 set")
long = background_step(100_000_000)
checks.check(until(lambda: frame() > 100, 20), "the long step is under way")
t0 = time.monotonic()
r = ctl("state", timeout=5)
checks.check(r.returncode == 0, f"state answers during a long step ({time.monotonic() - t0:.2f} s)")
r = ctl("pause", timeout=5)
checks.check(r.returncode == 0, "pause answers during a long step")
try:
    out, err = long.communicate(timeout=5)
    checks.check(long.returncode == 1 and "another client paused" in err and out.startswith("frame "),
                 f"pause ends the long step, which says so: {long.returncode} {out!r} {err!r}")
except subprocess.TimeoutExpired:
    long.kill()
    checks.check(False, "pause ends the long step within 5 s")
stopped = frame()
checks.check(until(lambda: frame() == stopped, 2), "after pause the world stands")

# A client that goes away leaves the world stepping for one chunk at most.
long = background_step(100_000_000)
checks.check(until(lambda: frame() > stopped + 100, 20), "a second long step is under way")
long.kill()
long.wait()
seen = []
settled = until(lambda: (seen.append(frame()), len(seen) > 3 and seen[-1] == seen[-2] == seen[-3])[1], 5)
checks.check(settled, f"the world stops stepping once its client is gone: {seen[-4:]}")

# The same with many frames asked in one call by a client of its own making
# (the raw <command>, no chunks): pause still takes effect within a frame.
cmd = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"ves-step-{os.getpid()}.xml")
with open(cmd, "w") as f:
    f.write('<command name="step"><data name="frames"><integer>100000000</integer></data></command>')
raw = subprocess.Popen([a.ves, "ctl", "raw", cmd], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
before = frame()
checks.check(until(lambda: frame() > before + 100, 20), "a raw long step is under way")
checks.check(ctl("state", timeout=5).returncode == 0 and ctl("pause", timeout=5).returncode == 0, "state and pause answer it")
try:
    raw.communicate(timeout=5)
    checks.check(True, "pause ends a raw long step")
except subprocess.TimeoutExpired:
    raw.kill()
    checks.check(False, "pause ends a raw long step within 5 s")
os.remove(cmd)

# An explorer that dies comes back with its world; listeners hear of it.
watch = subprocess.Popen([a.ves, "ctl", "watch"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
checks.check(ctl("set", "agents.count", "7").returncode == 0, "agents.count 7 set before the crash")
os.kill(explorer, signal.SIGKILL)
lines = read_until(proc, "explorer-restarted-pid", timeout=30)
explorer = int(lines[-1].split()[1])
checks.check(explorer != int(info["explorer-pid"]) and not process_gone(explorer), "the session restarted the explorer")
r = ctl("step", "5")
checks.check(r.returncode == 0 and r.stdout.strip() == "frame 5", f"clients go on after the restart: {r.stdout!r} {r.stderr!r}")
r = ctl("state")
checks.check(r.stdout.count("<agent ") == 7, "the restarted explorer has the world as last set (7 agents)")
try:
    heard = read_until(watch, "explorer-restarted 0", timeout=20)
except RuntimeError as e:
    heard = str(e)
checks.check("explorer-restarted 0" in str(heard), f"listeners hear that the explorer was restarted: {str(heard)[-300:]!r}")
watch.terminate()
watch.wait(timeout=10)

# Shutdown during a long step: every server gone within seconds.
long = background_step(100_000_000)
checks.check(until(lambda: frame() > 100, 20), "a long step before shutdown")
pids = [int(info["conductor-pid"]), explorer, int(info["engine-pid"]), int(info["unit-pid"])]
t0 = time.monotonic()
ctl("shutdown", timeout=10)
left = wait_gone(pids, timeout=5)
checks.check(not left, f"ctl shutdown during a long step stops every server ({left}, {time.monotonic() - t0:.2f} s)")
long.kill()
proc.wait(timeout=30)

# SIGTERM during a long step: the explorer is gone within about a second.
proc, info, pids = session()
explorer = int(info["explorer-pid"])
ctl("set", "agents.controller.speed", "0")
long = background_step(100_000_000)
checks.check(until(lambda: frame() > 100, 20), "a long step before SIGTERM")
t0 = time.monotonic()
os.kill(explorer, signal.SIGTERM)
gone = not wait_gone([explorer], timeout=2)
checks.check(gone, f"SIGTERM ends a stepping explorer within 2 s ({time.monotonic() - t0:.2f} s)")
long.kill()
proc.send_signal(signal.SIGTERM)
proc.wait(timeout=30)
for p in wait_gone(pids, timeout=10):
    os.kill(p, signal.SIGKILL)
checks.done()
