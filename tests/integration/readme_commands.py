"""The README's command lines, run as a reader would type them: every line of its
code blocks that starts with `build/bin/ves` or `ves`, in a fresh folder where
`build/bin/ves` is this build and `xml/` the source's. Each must exit 0. The few
that cannot run here are listed with the reason (and the test that covers them);
a README line that is neither run nor listed fails the test, so a new command in
the README is a new check."""
import os
import re
import shlex
import shutil
import subprocess
import tempfile

from common import free_port_base, Checks, args

a = args()
checks = Checks("readme_commands")

# Not run here, each with its reason. Patterns searched in the command's text.
NOT_HERE = {
    r"ves bench": "benchmarks print figures; their own tests run them (bench_* ctest)",
    r"thesis-sweep\.xml": "the thesis's whole 29,760 runs (25 min on 2 cores); sweeps.py runs sweeps and --resume",
    r"--slurm": "needs a cluster; sweep_slurm.py and slurm_cluster.py drive a real one",
    r"thesis-artifact": "1,920 runs each (1:20 on 2 cores); report_compare.py compares two sweeps",
    r"block-kinds\.xml": "a 1,200-run sweep; block_kinds.py runs its points",
    r"robustness\.xml": "a long sweep; block_kinds.py runs its faults",
    r"diffusion-10k\.xml$": "10,000 robots for 6,000 frames (minutes); world_scenarios.py runs it under VES_FULL_SCALE",
    r"orbit\.mp4": "a film of every frame of a whole run (a minute); render_outputs.py records films",
    r"--naming-start": "a session with its own omniNames; session_naming.py starts one",
    r"ves web": "serves until stopped; web_view.py drives it in headless chromium",
    r"ctl raw my-command\.xml": "run below with a real command document",
}


def readme_lines(text):
    lines, block = [], False
    for line in text.splitlines():
        if line.startswith("```"):
            block = not block
            continue
        s = line.strip()
        if block and (s.startswith("build/bin/ves ") or s.startswith("ves ")):
            lines.append(s)
    return lines


def commands(line):
    """Split a README line into commands (;, &&), dropping the comment and a trailing &."""
    body = line.split("   #")[0].split("  #")[0]
    out = []
    for part in re.split(r";|&&", body):
        part = part.strip()
        background = part.endswith("&")
        part = part.rstrip("&").strip()
        if part:
            out.append((part, background))
    return out


readme = open(os.path.join(a.source, "README.md")).read()
work = tempfile.mkdtemp(prefix="ves-readme-")
os.makedirs(os.path.join(work, "build", "bin"))
for tool in os.listdir(os.path.dirname(a.ves)):
    os.symlink(os.path.join(os.path.dirname(a.ves), tool), os.path.join(work, "build", "bin", tool))
os.symlink(os.path.join(a.source, "xml"), os.path.join(work, "xml"))
os.symlink(os.path.join(a.source, "share"), os.path.join(work, "share"))  # the examples the README runs
shutil.copy(os.path.join(a.source, "xml/scenarios/thesis-testcase.xml"), os.path.join(work, "my-scenario.xml"))
env = dict(os.environ, PATH=os.path.join(work, "build", "bin") + os.pathsep + os.environ["PATH"])
env.pop("DISPLAY", None)

base = free_port_base(3)
session = None
ran = 0
try:
    for line in readme_lines(readme):
        # A line is run whole or not at all (its later commands read what the first made).
        if any(re.search(key, cmd) for key in NOT_HERE for cmd, _ in commands(line)):
            continue
        for cmd, background in commands(line):
            argv = shlex.split(cmd)
            if argv[0] == "ves":
                argv[0] = "build/bin/ves"
            if argv[1] == "session":
                # The README's port base, or a free one: tests run side by side.
                if "--port-base" in argv:
                    argv[argv.index("--port-base") + 1] = str(base)
                else:
                    argv += ["--port-base", str(base)]
                if session:
                    subprocess.run(["build/bin/ves", "ctl", "shutdown"], cwd=work, env=env, timeout=60)
                    session.wait(timeout=60)
                session = subprocess.Popen(argv, cwd=work, env=env, stdout=subprocess.PIPE, text=True)
                for out in session.stdout:
                    if "session ready" in out:
                        break
                env["VES_CONDUCTOR"] = f"corbaloc::127.0.0.1:{base}/Conductor"
                ran += 1
                continue
            if argv[1:3] == ["ctl", "watch"]:
                # The README's watch waits for a completion: give it a run to watch.
                watcher = subprocess.Popen(argv, cwd=work, env=env, stdout=subprocess.PIPE, text=True)
                for out in watcher.stdout:
                    if out.startswith("watching"):
                        break
                subprocess.run(["build/bin/ves", "ctl", "start"], cwd=work, env=env, timeout=60)
                rest = watcher.communicate(timeout=300)[0]
                checks.check(watcher.returncode == 0 and "completed " in rest, f"README: {cmd}: {watcher.returncode}")
                ran += 1
                continue
            r = subprocess.run(argv, cwd=work, env=env, capture_output=True, text=True, timeout=300)
            ran += 1
            checks.check(r.returncode == 0, f"README: {cmd}: exit {r.returncode}: {r.stderr.strip()[-300:]}")
            if argv[1:3] == ["ctl", "shutdown"] and session:
                session.wait(timeout=60)
                session = None
    # The one illustrative document: a real <command> for ctl raw.
    if session is None:
        session = subprocess.Popen(["build/bin/ves", "session", "xml/scenarios/thesis-testcase.xml", "--port-base", str(base)],
                                   cwd=work, env=env, stdout=subprocess.PIPE, text=True)
        for out in session.stdout:
            if "session ready" in out:
                break
    with open(os.path.join(work, "my-command.xml"), "w") as f:
        f.write('<command name="step"><data name="frames"><integer>5</integer></data></command>')
    r = subprocess.run(["build/bin/ves", "ctl", "raw", "my-command.xml"], cwd=work, env=env, capture_output=True, text=True, timeout=60)
    checks.check(r.returncode == 0, f"README: ctl raw my-command.xml: {r.stderr.strip()}")
finally:
    if session:
        subprocess.run(["build/bin/ves", "ctl", "shutdown"], cwd=work, env=env, timeout=60)
        try:
            session.wait(timeout=60)
        except subprocess.TimeoutExpired:
            session.kill()

checks.check(ran >= 30, f"the README's commands were found and run: {ran}")
# What the README says they make is there.
for made in ["out.csv", "trace.csv", "final.png", "run.mp4", "f.png", "report/table.md", "report/contour.png",
             "ck/checkpoint-000001000.xml", "p.csv", "now.png", "now.xml", "top.png", "thesis-quick.sqlite"]:
    checks.check(os.path.exists(os.path.join(work, made)), f"README's {made} was made")
checks.check(len([f for f in os.listdir(os.path.join(work, "frames"))]) > 10 if os.path.isdir(os.path.join(work, "frames")) else False,
             "README's frames/ holds the frames")
# Databases at rest are one file: no -wal or -shm left beside them.
leftovers = [f for f in os.listdir(work) if f.endswith("-wal") or f.endswith("-shm")]
checks.check(not leftovers, f"no WAL or shared-memory files left: {leftovers}")
shutil.rmtree(work, ignore_errors=True)
checks.done()
