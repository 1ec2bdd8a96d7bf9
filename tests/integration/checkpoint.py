#!/usr/bin/env python3
"""Checkpoints: `ves run --checkpoint-every N --checkpoint DIR` and
`ves run --restore FILE` on the thesis case and cross-41 (runs restored at
several frames give the uninterrupted run's placements byte for byte, and its
trace from that frame on); refusals of another scenario, other --set values,
a cut or damaged file, another VES version, a world that cannot be saved and
a folder VES did not make, each one line and exit 2 with nothing written;
and `ves ctl save` / `ves ctl restore` on a live session: restored, the world
steps on to the very state it had reached."""
import os
import shutil
import subprocess
import tempfile

from common import Checks, args, free_port_base, run, start_session, with_preload

a = args()
checks = Checks("checkpoint")
tmp = tempfile.mkdtemp(prefix="ves-checkpoint-")
scen = lambda n: os.path.join(a.source, "xml/scenarios", n)


def trace_after(path, frame):
    lines = open(path).read().splitlines(keepends=True)
    return [lines[0]] + [l for l in lines[1:] if int(l.split(",", 1)[0]) > frame]


for name, seed in (("thesis-testcase.xml", "3"), ("cross-41.xml", "5")):
    d = os.path.join(tmp, name)
    os.makedirs(d)
    full_p, full_t, ck = os.path.join(d, "full.csv"), os.path.join(d, "full-trace.csv"), os.path.join(d, "ck")
    r = run(a.ves, "run", scen(name), "--seed", seed, "--checkpoint-every", "500", "--checkpoint", ck,
            "--placements", full_p, "--trace", full_t, "--trace-every", "7")
    checks.check(r.returncode == 0 and os.path.isdir(ck), f"{name}: the run with checkpoints: {r.stderr}")
    files = sorted(os.listdir(ck)) if os.path.isdir(ck) else []
    checks.check(len(files) >= 3 and files[0] == "checkpoint-000000500.xml", f"{name}: checkpoints written: {files}")
    for f in files[:3]:
        frame = int(f[len("checkpoint-"):-len(".xml")])
        p, t = os.path.join(d, f"p{frame}.csv"), os.path.join(d, f"t{frame}.csv")
        r = run(a.ves, "run", scen(name), "--seed", seed, "--restore", os.path.join(ck, f), "--placements", p,
                "--trace", t, "--trace-every", "7")
        same_p = r.returncode == 0 and open(p).read() == open(full_p).read()
        same_t = r.returncode == 0 and open(t).read().splitlines(keepends=True) == trace_after(full_t, frame)
        checks.check(same_p and same_t, f"{name} restored at frame {frame}: placements {same_p}, trace {same_t} {r.stderr}")

ck = os.path.join(tmp, "thesis-testcase.xml", "ck", "checkpoint-000001500.xml")
text = open(ck).read()

# The same run on two threads writes the same checkpoints (but for the scenario's
# threads attribute), and either restores on any thread count.
ck2 = os.path.join(tmp, "ck-threads")
r = run(a.ves, "run", scen("thesis-testcase.xml"), "--seed", "3", "--threads", "2",
        "--checkpoint-every", "1500", "--checkpoint", ck2)
other = open(os.path.join(ck2, "checkpoint-000001500.xml")).read() if r.returncode in (0, 1) else ""
strip = lambda t: "\n".join(l for l in t.splitlines() if "<run " not in l)
checks.check(other and strip(other) == strip(text), "two threads: the same checkpoint, byte for byte")
p2 = os.path.join(tmp, "p-threads.csv")
r = run(a.ves, "run", scen("thesis-testcase.xml"), "--seed", "3", "--threads", "1", "--restore",
        os.path.join(ck2, "checkpoint-000001500.xml"), "--placements", p2)
checks.check(r.returncode == 0 and open(p2).read() == open(os.path.join(tmp, "thesis-testcase.xml", "full.csv")).read(),
             f"a two-thread checkpoint restored on one thread: the same placements {r.stderr}")


def write(name, content):
    path = os.path.join(tmp, name)
    open(path, "w").write(content)
    return path


core_at = text.index("<core ") + 300
bad = {
    "another scenario": ([scen("cross-41.xml"), "--seed", "3", "--restore", ck], "another scenario"),
    "another seed": ([scen("thesis-testcase.xml"), "--seed", "4", "--restore", ck], "another scenario"),
    "a cut file": ([scen("thesis-testcase.xml"), "--seed", "3", "--restore", write("cut.xml", text[:30000])], "cut.xml:"),
    "another version": ([scen("thesis-testcase.xml"), "--seed", "3", "--restore",
                         write("old.xml", text.replace('ves="', 'ves="0.0.0-', 1))], "was made by VES 0.0.0-"),
    "a damaged core": ([scen("thesis-testcase.xml"), "--seed", "3", "--restore",
                        write("damaged.xml", text[:core_at] + ("A" if text[core_at] != "A" else "B") + text[core_at + 1:])],
                       "damaged"),
    "a missing state value": ([scen("thesis-testcase.xml"), "--seed", "3", "--restore",
                               write("nostate.xml", text.replace('key="angle"', 'key="angel"', 1))], "'angle' is missing"),
    "a world that cannot be saved": ([scen("diffusion-100.xml"), "--set", "run.physics-regions=2", "--checkpoint-every", "10",
                                      "--checkpoint", os.path.join(tmp, "never")], "one physics region"),
}
import re
crafted = {"an entity that does not exist": (re.sub(r'key="fetching">[0-9]+<', 'key="fetching">999999<', text, count=1), "entity of this world"),
           "a face that does not exist": (re.sub(r'key="follow.face">[0-9]+<', 'key="follow.face">9<', text, count=1), "not a face")}
for what, (content, expect) in crafted.items():
    bad[what] = ([scen("thesis-testcase.xml"), "--seed", "3", "--restore", write(what.replace(" ", "-") + ".xml", content)], expect)
os.makedirs(os.path.join(tmp, "foreign"))
open(os.path.join(tmp, "foreign", "notes.txt"), "w").write("mine")
bad["a folder VES did not make"] = ([scen("thesis-testcase.xml"), "--checkpoint-every", "10", "--checkpoint",
                                     os.path.join(tmp, "foreign")], "notes.txt")
for what, (argv, expect) in bad.items():
    out = os.path.join(tmp, "never.csv")
    r = run(a.ves, "run", *argv, "--placements", out)
    checks.check(r.returncode == 2 and expect in r.stderr and len(r.stderr.strip().splitlines()) == 1 and not os.path.exists(out),
                 f"{what}: refused in one line, nothing written: {r.returncode} {r.stderr.strip()}")
checks.check(not os.path.exists(os.path.join(tmp, "never")), "no checkpoint folder made for a world that cannot be saved")
checks.check(os.listdir(os.path.join(tmp, "foreign")) == ["notes.txt"], "the foreign folder is left as it was")

# A live session.
env = dict(os.environ)
env.pop("DISPLAY", None)
base = free_port_base(3)
session, _ = start_session(a.ves, scen("thesis-testcase.xml"), env, base)
conductor = f"corbaloc::127.0.0.1:{base}/Conductor"
ctl = lambda *argv: run(a.ves, "ctl", "--conductor", conductor, *argv)
try:
    saved = os.path.join(tmp, "live.xml")
    checks.check(ctl("step", "800").returncode == 0 and ctl("save", saved).returncode == 0 and os.path.getsize(saved) > 1000,
                 "ves ctl save after 800 frames")
    ctl("step", "500")
    later = ctl("state").stdout
    r = ctl("restore", saved)
    checks.check(r.returncode == 0 and 'frame="800"' in ctl("state").stdout, f"ves ctl restore: back at frame 800 {r.stderr}")
    ctl("step", "500")
    checks.check(ctl("state").stdout == later, "restored, 500 more frames reach the very state the session had")
    r = ctl("restore", os.path.join(tmp, "damaged.xml"))
    checks.check(r.returncode != 0 and "damaged" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
                 f"a damaged checkpoint is refused by the session: {r.stderr.strip()}")
    r = ctl("restore", os.path.join(tmp, "cut.xml"))
    checks.check(r.returncode == 2 and "cut.xml:" in r.stderr, f"a cut checkpoint is refused before it is sent: {r.stderr.strip()}")
    checks.check(ctl("state").stdout == later, "the session still serves its world after the refusals")
    # The same from Python.
    build = os.path.dirname(os.path.dirname(a.ves))
    probe = ("import sys, ves\nc = ves.connect(sys.argv[1])\nc.restore(sys.argv[2])\nf0 = c.state()['frame']\n"
             "c.step(100)\nc.save(sys.argv[3])\nc.restore(sys.argv[3])\nprint(f0, c.state()['frame'])\n")
    py = os.path.join(tmp, "again.xml")
    r = subprocess.run(["/usr/bin/python3", "-c", probe, conductor, saved, py], capture_output=True, text=True,
                       env=with_preload(dict(env, PYTHONPATH=os.path.join(build, "python"))), timeout=120)
    checks.check(r.returncode == 0 and r.stdout.split() == ["800", "900"] and os.path.exists(py),
                 f"Python: restore, step, save, restore: {r.stdout} {r.stderr[-300:]}")
finally:
    ctl("shutdown")
    session.wait(timeout=30)
shutil.rmtree(tmp, ignore_errors=True)
checks.done()
