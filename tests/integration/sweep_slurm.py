"""ves sweep --slurm through a real one-node Slurm (munged, slurmctld, slurmd on
127.0.0.1): thesis-quick's 105 rows equal a local sweep's; with one array task
cancelled mid-way nothing is lost or doubled; Ctrl-C leaves no job in squeue and
--resume finishes; --dry-run writes the batch script and submits nothing."""
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time

from common import Checks, args, sweep_count, sweep_rows
from slurm_cluster import SlurmCluster

a = args()
checks = Checks("sweep_slurm")
if not all(shutil.which(x) for x in ("slurmctld", "slurmd", "sbatch", "munged")):
    print("sweep_slurm: Slurm is not installed (scripts/setup installs it); skipped")
    raise SystemExit(77)
quick = os.path.join(a.source, "xml/sweeps/thesis-quick.xml")
tmp = tempfile.mkdtemp(prefix="ves-slurm-sweep-")
TIMING = {"wall_seconds", "unit", "host", "finished_at", "attempts"}


def comparable(db):
    return [{k: v for k, v in r.items() if k not in TIMING} for r in sweep_rows(db)]


env = dict(os.environ)
env.pop("DISPLAY", None)
local_db = os.path.join(tmp, "local.sqlite")
r = subprocess.run([a.ves, "sweep", quick, "--units", "2", "--db", local_db], capture_output=True, text=True,
                   timeout=900, env=env)
checks.check(r.returncode == 0 and sweep_count(local_db) == 105, f"the local sweep: {r.returncode} {r.stderr[-300:]}")
reference = comparable(local_db)


def start(db, *extra):
    p = subprocess.Popen([a.ves, "sweep", quick, "--slurm", "--units", "2", "--db", db, "--listen", "127.0.0.1", *extra],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=cluster.env())
    job = None
    while job is None:
        line = p.stdout.readline()
        if not line:
            break
        m = re.match(r"slurm job (\d+): 2 units", line)
        job = m.group(1) if m else None
    return p, job


def wait_for(ready, proc, timeout=180):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and proc.poll() is None:
        if ready():
            return True
        time.sleep(0.1)  # polling the database and Slurm for progress
    return False


with SlurmCluster() as cluster:
    # The whole sweep through Slurm: the same rows as the local sweep.
    db = os.path.join(tmp, "slurm.sqlite")
    p, job = start(db)
    out, err = p.communicate(timeout=900)
    checks.check(job is not None and p.returncode == 0, f"ves sweep --slurm completes: {p.returncode} {err[-600:]}")
    checks.check(comparable(db) == reference, "105 rows identical to the local sweep's (but for timing and units)")
    units = {r["unit"] for r in sweep_rows(db)}
    checks.check(units and all(u.startswith(f"slurm-{job}_") for u in units), f"runs made by the Slurm tasks: {units}")
    script = os.path.join(tmp, "slurm.slurm.sh")
    text = open(script).read() if os.path.exists(script) else ""
    checks.check("#SBATCH --array=0-1" in text and "ves-unit" in text, f"the batch script is next to the database: {text[:300]}")
    checks.check(cluster.squeue(job) == [], f"nothing of job {job} left in squeue: {cluster.squeue(job)}")
    checks.check("slurm: " in err and "running" in err and "pending" in err, f"progress says what Slurm runs: {err[-300:]}")

    # One array task cancelled mid-way: its run goes to the other unit; nothing lost or doubled.
    db = os.path.join(tmp, "cancel.sqlite")
    p, job = start(db)
    got = wait_for(lambda: sweep_count(db) >= 20 and cluster.squeue(job).count("R") == 2, p)
    checks.check(got, "both units running and 20 runs committed")
    subprocess.run(["scancel", f"{job}_1"], env=cluster.env(), check=False)
    out, err = p.communicate(timeout=900)
    rows = sweep_rows(db)
    checks.check(p.returncode == 0 and comparable(db) == reference,
                 f"with task 1 cancelled: 105 rows, each run once, equal to the local sweep ({p.returncode}, {len(rows)} rows): {err[-600:]}")
    checks.check(len({r["run"] for r in rows}) == len(rows) == 105, "no run lost or doubled")
    # Its run is handed back uncounted when the signal finds it running; one sent
    # to it just as the signal came can still cost an attempt (never more).
    checks.check(max(r["attempts"] for r in rows) <= 2 and sum(r["attempts"] > 1 for r in rows) <= 1,
                 f"the cancelled unit cost at most one retried run: {sorted(r['attempts'] for r in rows)[-3:]}")

    # Ctrl-C: the job array is cancelled, nothing left queued or running; --resume finishes.
    db = os.path.join(tmp, "interrupt.sqlite")
    p, job = start(db)
    wait_for(lambda: sweep_count(db) >= 10, p)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    checks.check(p.returncode == 1 and "--resume" in err, f"Ctrl-C: exit 1 naming --resume: {p.returncode} {err[-300:]}")
    checks.check(cluster.squeue(job) == [], f"Ctrl-C leaves no task of job {job} in squeue: {cluster.squeue(job)}")
    before = sweep_count(db)
    p, job = start(db, "--resume")
    out, err = p.communicate(timeout=900)
    checks.check(p.returncode == 0 and comparable(db) == reference and before < 105,
                 f"--resume through Slurm finishes the sweep ({before} were committed): {err[-300:]}")

    # A time limit: each unit takes no run it could not finish 20 s before it, then
    # leaves by itself; what was committed stays whole, and --resume finishes.
    db = os.path.join(tmp, "limit.sqlite")
    p, job = start(db, "--time", "0:24")
    left = wait_for(lambda: cluster.squeue(job) == [], p, timeout=120)
    checks.check(left, f"both units left before their limit: {cluster.squeue(job)}")
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=120)
    logs = "".join(open(os.path.join(tmp, f)).read() for f in os.listdir(tmp) if f.startswith("thesis-quick.slurm-"))
    rows = sweep_rows(db)
    checks.check("the time limit is near; leaving" in logs, f"the units said why they left: {logs[-300:]}")
    # (On a slow machine, a sanitizer build or a loaded one, a unit may leave before
    # its first run ends, or be ended by Slurm at its limit in the middle of it:
    # that run alone is then tried again, as with the cancelled unit above.)
    attempts = sorted(r["attempts"] for r in rows)
    checks.check(len(rows) < 105 and len({r["run"] for r in rows}) == len(rows) and max(attempts, default=1) <= 2 and
                 sum(a > 1 for a in attempts) <= 1,
                 f"{len(rows)} whole runs committed before the limit, none twice, at most one retried: {attempts[-3:]}")
    p, job = start(db, "--resume")
    out, err = p.communicate(timeout=900)
    checks.check(p.returncode == 0 and comparable(db) == reference, f"--resume after the limit finishes the sweep: {err[-300:]}")

    # --dry-run: the script only.
    db = os.path.join(tmp, "dry.sqlite")
    r = subprocess.run([a.ves, "sweep", quick, "--slurm", "--dry-run", "--units", "3", "--time", "1:30:00",
                        "--partition", "test", "--sbatch-arg=--mem=100M", "--db", db],
                       capture_output=True, text=True, env=cluster.env(), timeout=120)
    text = open(os.path.join(tmp, "dry.slurm.sh")).read() if r.returncode == 0 else ""
    checks.check(r.returncode == 0 and "#SBATCH --array=0-2" in text and "#SBATCH --time=1:30:00" in text and
                 "#SBATCH --partition=test" in text and "#SBATCH --mem=100M" in text and "--time-limit 5400" in text,
                 f"--dry-run writes the script: {r.stdout} {r.stderr} {text}")
    queued = subprocess.run(["squeue", "-h"], capture_output=True, text=True, env=cluster.env()).stdout.strip()
    checks.check(not os.path.exists(db) and queued == "", f"--dry-run submits nothing and makes no database: {queued}")
    r = subprocess.run([a.ves, "sweep", quick, "--slurm", "--time", "soon", "--db", db], capture_output=True, text=True,
                       env=cluster.env(), timeout=60)
    checks.check(r.returncode == 2 and "--time soon" in r.stderr, f"a bad --time is refused: {r.stderr}")
shutil.rmtree(tmp)
checks.done()
