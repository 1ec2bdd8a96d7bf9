"""Sweeps that cannot hang and databases VES does not spoil (issue: Hardening II, points 5, 7, 9, 10).

- A bad --db (missing folder, a text file, a foreign or damaged SQLite file) is
  refused first, in one line, exit 2, before any server starts, and is left
  byte for byte as it was.
- A second sweep on a database in use is refused at once.
- A run that crashes its unit is recorded as failed with the reason and the
  sweep ends.
- A valid database on a read-only mount can be reported on.
- Runs that cannot be written (a full disk) are named as such in the summary."""
import hashlib
import os
import shutil
import signal
import sqlite3
import subprocess
import tempfile
import time

from common import Checks, args, read_until

a = args()
a.ves = os.path.abspath(a.ves)
a.source = os.path.abspath(a.source)
build = os.path.dirname(os.path.dirname(a.ves))
checks = Checks("sweep_hardening")
work = tempfile.mkdtemp(prefix="ves-sweeps-")
env = dict(os.environ)
env.pop("DISPLAY", None)
env["VES_PLUGIN_PATH"] = os.path.join(build, "test-plugins", "crashing")
thesis = open(os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")).read()


def write(name, text):
    with open(os.path.join(work, name), "w") as f:
        f.write(text)
    return os.path.join(work, name)


def sweep(*argv, timeout=600):
    return subprocess.run([a.ves, "sweep", *argv], cwd=work, capture_output=True, text=True, timeout=timeout, env=env)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()


def refused_first(r, pattern, what):
    lines = r.stderr.strip().splitlines()
    checks.check(r.returncode == 2, f"{what}: exit 2 ({r.returncode})")
    checks.check(len(lines) == 1 and lines[0].startswith("ves: ") and pattern in lines[0], f"{what}: one line with {pattern!r}: {lines}")
    checks.check("engine-pid" not in r.stdout and "unit-pid" not in r.stdout, f"{what}: refused before any server started: {r.stdout!r}")


# A small thesis sweep: 2 runs of 60 frames.
write("small-scenario.xml", thesis.replace('frames-max="200000"', 'frames-max="60"'))
small = write("small.xml", '<sweep name="small" scenario="small-scenario.xml" repetitions="1" base-seed="1" database="small.sqlite">'
                           '<axis path="agents.count"><value>2</value><value>3</value></axis></sweep>')

# Bad databases, refused first and untouched.
foreign = os.path.join(work, "foreign.sqlite")
con = sqlite3.connect(foreign)
con.execute("create table runs(x int)")
con.commit()
con.close()
before = digest(foreign)
refused_first(sweep(small, "--db", foreign), "is not a VES results database", "a foreign SQLite database")
checks.check(digest(foreign) == before and not os.path.exists(foreign + "-wal"), "the foreign database is untouched (no columns, no tables, no WAL)")
text = write("notes.sqlite", "just my notes\n")
refused_first(sweep(small, "--db", text), "is not a VES results database", "a text file as --db")
checks.check(open(text).read() == "just my notes\n", "the text file is untouched")
refused_first(sweep(small, "--db", os.path.join(work, "no-such-folder", "x.sqlite")), "does not exist", "a --db in a missing folder")

# A good database, then the same damaged: --resume and report refuse it.
r = sweep(small, "--units", "1")
good = os.path.join(work, "small.sqlite")
checks.check(r.returncode == 0 and os.path.exists(good), f"the small sweep runs: {r.returncode} {r.stderr[-300:]!r}")
damaged = os.path.join(work, "damaged.sqlite")
shutil.copy(good, damaged)
with open(damaged, "r+b") as f:  # garbage over the pages after the first (the tables' b-trees)
    f.seek(4096 + 100)
    f.write(os.urandom(3000))
    f.seek(2 * 4096)
    f.write(os.urandom(4096))
refused_first(sweep(small, "--resume", "--db", damaged), "is damaged", "--resume of a damaged database")
r = subprocess.run([a.ves, "report", damaged, "--out", os.path.join(work, "rep-damaged")], capture_output=True, text=True, env=env)
checks.check(r.returncode == 2 and "is damaged" in r.stderr, f"report of a damaged database says so: {r.returncode} {r.stderr!r}")

# Two sweeps on one database at once: the second is refused at once.
write("slow-scenario.xml", thesis.replace('frames-max="200000"', 'frames-max="20000"'))
slow = write("slow.xml", '<sweep name="slow" scenario="slow-scenario.xml" repetitions="20" base-seed="1" database="slow.sqlite">'
                         '<axis path="agents.count"><value>24</value></axis></sweep>')
first = subprocess.Popen([a.ves, "sweep", slow, "--units", "1"], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, env=env)
read_until(first, "sweep slow ", timeout=60)  # submitted: its engine holds the database
t0 = time.monotonic()
second = sweep(slow, "--units", "1", timeout=60)
refused_first(second, "is in use by another sweep", "a second sweep on a database in use")
checks.check(time.monotonic() - t0 < 20, f"refused at once ({time.monotonic() - t0:.1f} s)")
first.send_signal(signal.SIGINT)
_, err = first.communicate(timeout=60)
con = sqlite3.connect(os.path.join(work, "slow.sqlite"))
rows = con.execute("select count(*) from runs").fetchone()[0]
con.close()
checks.check(f"{rows} of 20 runs are committed" in err, f"the interrupted sweep counts what is committed ({rows}): {err[-200:]!r}")

# Runs that crash their unit: recorded as failed with the reason, and the sweep ends.
write("crash-scenario.xml", thesis.replace('frames-max="200000"', 'frames-max="40"')
      .replace('<controller plugin="builder" speed="4" follow-speed="2" slow-speed="1" slow-zone="site" slow-radius="1.614"/>',
               '<controller plugin="crashing" crash-at="0"/>'))
crash = write("crash.xml", '<sweep name="crash" scenario="crash-scenario.xml" repetitions="1" base-seed="1" database="crash.sqlite">'
                           '<axis path="agents.controller.crash-at"><value>0</value><value>5</value></axis></sweep>')
r = sweep(crash, "--units", "1", timeout=300)
checks.check(r.returncode == 1 and "1 failed" in r.stdout, f"the crashing sweep ends, one run failed: {r.returncode} {r.stdout[-300:]!r} {r.stderr[-300:]!r}")
con = sqlite3.connect(os.path.join(work, "crash.sqlite"))
got = con.execute('select "agents.controller.crash-at", failure, attempts from runs order by run').fetchall()
con.close()
checks.check(len(got) == 2 and got[0][1] is None and got[1][1] and "stopped answering" in got[1][1] and got[1][2] == 3,
             f"the crashing run is recorded as failed after 3 tries, the other ran: {got}")

# A valid database on a read-only mount: report reads it.
ro = os.path.join(work, "ro")
os.mkdir(ro)
if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", ro], capture_output=True).returncode == 0:
    try:
        shutil.copy(good, os.path.join(ro, "small.sqlite"))
        subprocess.run(["mount", "-o", "remount,ro", ro], check=True)
        r = subprocess.run([a.ves, "report", os.path.join(ro, "small.sqlite"), "--out", os.path.join(work, "rep-ro")],
                           capture_output=True, text=True, env=env)
        checks.check(r.returncode == 0 and os.path.exists(os.path.join(work, "rep-ro", "table.csv")),
                     f"report of a database on a read-only mount: {r.returncode} {r.stderr[-300:]!r}")
    finally:
        subprocess.run(["umount", ro])

    # A disk that fills during the sweep: the summary says the writes failed.
    disk = os.path.join(work, "disk")
    os.mkdir(disk)
    subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", disk], check=True)
    try:
        full = write("full.xml", '<sweep name="full" scenario="slow-scenario.xml" repetitions="8" base-seed="1" '
                                 f'database="{disk}/full.sqlite"><axis path="agents.count"><value>24</value></axis></sweep>')
        p = subprocess.Popen([a.ves, "sweep", full, "--units", "1"], cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=env)
        read_until(p, "sweep full ", timeout=60)
        with open(os.path.join(disk, "filler"), "wb") as f:
            try:
                while True:
                    f.write(b"x" * 65536)
                    f.flush()
            except OSError:
                pass
        out, err = p.communicate(timeout=600)
        checks.check(p.returncode == 1 and "could not be written to the database" in err,
                     f"a full disk's summary says the writes failed: {p.returncode} {err[-400:]!r}")
    finally:
        subprocess.run(["umount", disk])
else:
    print("sweep_hardening: no tmpfs could be mounted here; the read-only and full-disk checks were not run")
shutil.rmtree(work)
checks.done()
