"""Noise on the reading sensors and the motion actuators (`noise`: a Gaussian
standard deviation in the reading's or command's unit, 0 by default): noise 0
leaves a run byte for byte as it was;
noise changes courses; the same seed gives the same bytes on 1 and 2 threads;
a checkpointed noisy run continues exactly; a negative noise is refused."""
import filecmp
import os
import shutil
import tempfile

from common import Checks, args, run

a = args()
checks = Checks("sensor_noise")
tmp = tempfile.mkdtemp(prefix="ves-noise-")
thesis = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
diffusion = os.path.join(a.source, "xml/scenarios/diffusion-100.xml")
out = lambda name: os.path.join(tmp, name)


def placements(name, *sets, extra=()):
    argv = ["run", thesis, "--placements", out(name), *extra]
    for s in sets:
        argv += ["--set", s]
    r = run(a.ves, *argv)
    checks.check(r.returncode == 0, f"{name}: {r.stderr.strip()[-300:]}")
    return open(out(name)).read() if os.path.exists(out(name)) else ""


plain = placements("plain.csv")
for sensor in ("obstacle", "block", "site"):
    zero = placements(f"{sensor}-0.csv", f"agents.sensor[{sensor}].noise=0")
    checks.check(zero == plain and plain, f"noise 0 on sensor '{sensor}': the same placements byte for byte")
noisy = {}
for sensor, sigma in (("obstacle", "0.5"), ("block", "0.3"), ("site", "0.3")):
    noisy[sensor] = placements(f"{sensor}.csv", f"agents.sensor[{sensor}].noise={sigma}", extra=("--threads", "1"))
    checks.check(noisy[sensor] and noisy[sensor] != plain, f"noise {sigma} on sensor '{sensor}' changes the run")
    two = placements(f"{sensor}-t2.csv", f"agents.sensor[{sensor}].noise={sigma}", extra=("--threads", "2"))
    checks.check(two == noisy[sensor], f"noise on '{sensor}': the same bytes on 1 and 2 threads")
checks.check(len({noisy["obstacle"], noisy["block"], noisy["site"]}) == 3, "each sensor's noise is its own")

# The diffusion robots' proximity ring, traced.
def diffusion_traces(device, noisy):
    """Traces of the diffusion robots with `device`'s noise 0 and `noisy` on 1 and 2 threads."""
    got = {}
    for sigma, threads in (("0", "1"), (noisy, "1"), (noisy, "2")):
        name = f"{device.replace('[', '-').replace(']', '')}-{sigma}-{threads}.csv"
        r = run(a.ves, "run", diffusion, "--frames-max", "200", "--threads", threads, "--set", f"agents.{device}.noise={sigma}",
                "--trace", out(name), "--trace-every", "20")
        checks.check(r.returncode == 0, f"diffusion, {device} noise {sigma}, {threads} threads: {r.stderr[-300:]}")
        got[(sigma, threads)] = open(out(name)).read() if os.path.exists(out(name)) else ""
    return got


traces = diffusion_traces("sensor[proximity]", "0.05")
base = os.path.join(tmp, "diffusion-base.csv")
r = run(a.ves, "run", diffusion, "--frames-max", "200", "--threads", "1", "--trace", base, "--trace-every", "20")
checks.check(os.path.exists(base) and open(base).read() == traces[("0", "1")], "proximity noise 0 is the plain run")
checks.check(traces[("0.05", "1")] != traces[("0", "1")], "proximity noise changes the robots' courses")
checks.check(traces[("0.05", "1")] == traces[("0.05", "2")] and traces[("0.05", "1")], "and is the same on 1 and 2 threads")

# The devices the worlds give their agents, declared to set their noise: the
# thesis agents' positioning sensor and holonomic drive.
with open(thesis) as f:
    text = f.read()


def declared(name, position, drive):
    devices = (f'<sensor label="position" plugin="positioning" noise="{position}"/>'
               f'<actuator label="drive" plugin="holonomic" noise="{drive}"/></agents>')
    path = out(name)
    with open(path, "w") as f:
        f.write(text.replace("</agents>", devices, 1))
    return path


for name, position, drive in (("devices-0", "0", "0"), ("position", "0.05", "0"), ("drive", "0", "0.2")):
    runs = {}
    for threads in ("1", "2"):
        r = run(a.ves, "run", declared(name + ".xml", position, drive), "--threads", threads, "--placements", out(f"{name}-{threads}.csv"))
        checks.check(r.returncode == 0, f"{name}, {threads} threads: {r.stderr.strip()[-300:]}")
        runs[threads] = open(out(f"{name}-{threads}.csv")).read() if os.path.exists(out(f"{name}-{threads}.csv")) else ""
    if name == "devices-0":
        checks.check(runs["1"] == plain and runs["2"] == plain, "positioning and drive declared with noise 0: the same placements byte for byte")
    else:
        checks.check(runs["1"] and runs["1"] != plain, f"noise on the {name}: the run changes")
        checks.check(runs["1"] == runs["2"], f"noise on the {name}: the same bytes on 1 and 2 threads")

# The diffusion robots' wheels.
wheels = diffusion_traces("actuator[wheels]", "0.005")
checks.check(wheels[("0", "1")] == traces[("0", "1")], "wheel noise 0 is the plain run")
checks.check(wheels[("0.005", "1")] != wheels[("0", "1")], "wheel noise changes the robots' courses")
checks.check(wheels[("0.005", "1")] == wheels[("0.005", "2")] and wheels[("0.005", "1")], "and is the same on 1 and 2 threads")

# A noisy run checkpointed and restored goes on exactly as the uninterrupted one.
ck = out("ck")
r = run(a.ves, "run", thesis, "--set", "agents.sensor[obstacle].noise=0.5", "--threads", "1", "--checkpoint-every", "1000",
        "--checkpoint", ck)
checks.check(r.returncode == 0, f"checkpoints of a noisy run: {r.stderr[-300:]}")
r = run(a.ves, "run", "--restore", os.path.join(ck, "checkpoint-000001000.xml"), "--placements", out("restored.csv"))
checks.check(r.returncode == 0 and os.path.exists(out("restored.csv")) and filecmp.cmp(out("restored.csv"), out("obstacle.csv"), shallow=False),
             f"restored at frame 1000, the noisy run's placements byte for byte: {r.stderr[-300:]}")

r = run(a.ves, "run", thesis, "--set", "agents.sensor[obstacle].noise=-1")
checks.check(r.returncode == 2 and "--set agents.sensor[obstacle].noise=-1" in r.stderr and "must be >= 0" in r.stderr,
             f"a negative noise is refused: {r.stderr.strip()}")
shutil.rmtree(tmp, ignore_errors=True)
checks.done()
