"""Outputs never replace what VES did not write (issue: Hardening II, point 1 and 6).

Device nodes and FIFOs at an output path are written in place and stay what
they were; a symlink is followed and stays a link; a user's own file is
replaced only with --overwrite; VES's own outputs are replaced by a rerun; a
write that fails (a full device, a full filesystem, a full standard output)
fails the command with one line and leaves no half-written file. Every node is
made here, in a temporary folder (mknod, mkfifo): no device of the machine is
ever written."""
import os
import stat
import subprocess
import tempfile
import threading

from common import Checks, args

a = args()
a.ves = os.path.abspath(a.ves)
checks = Checks("output_nodes")
scenario = os.path.join(os.path.abspath(a.source), "xml/scenarios/thesis-testcase.xml")
work = tempfile.mkdtemp(prefix="ves-nodes-")
env = dict(os.environ)
env.pop("DISPLAY", None)


def ves(*argv, stdout=subprocess.PIPE):
    return subprocess.run([a.ves, *argv], cwd=work, stdout=stdout, stderr=subprocess.PIPE, text=True, timeout=300, env=env)


def path(name):
    return os.path.join(work, name)


def kind(name):
    st = os.lstat(path(name))
    for test, what in ((stat.S_ISCHR, "char"), (stat.S_ISFIFO, "fifo"), (stat.S_ISLNK, "link"), (stat.S_ISREG, "file")):
        if test(st.st_mode):
            return what
    return "other"


def one_line(r, pattern, what):
    lines = r.stderr.strip().splitlines()
    checks.check(len(lines) == 1 and lines[0].startswith("ves: ") and pattern in lines[0], f"{what}: one line with {pattern!r}: {lines}")


short = ["run", scenario, "--frames-max", "40"]

# A null device and a FIFO of our own, as --placements and --trace.
os.mknod(path("mynull"), 0o666 | stat.S_IFCHR, os.makedev(1, 3))
os.mkfifo(path("myfifo"))
got = {}


def drain():
    with open(path("myfifo"), "rb") as f:
        got["fifo"] = f.read()


reader = threading.Thread(target=drain, daemon=True)  # never holds the test up if the FIFO is gone
reader.start()
r = ves(*short, "--placements", "mynull", "--trace", "myfifo")
reader.join(timeout=60)
checks.check(r.returncode in (0, 1) and not r.stderr.strip(), f"a run into a null device and a FIFO runs: {r.returncode} {r.stderr!r}")
checks.check(kind("mynull") == "char" and kind("myfifo") == "fifo", f"the nodes stay nodes: {kind('mynull')}, {kind('myfifo')}")
checks.check(got.get("fifo", b"").startswith(b"frame,agent,x,y,mode,holding,heading\n1,0,"), f"the trace went through the FIFO: {got.get('fifo', b'')[:60]!r}")
checks.check(not [n for n in os.listdir(work) if "partial" in n], f"no staging file left: {os.listdir(work)}")

# A full device: the write fails, the command says so in one line, exit 1.
os.mknod(path("myfull"), 0o666 | stat.S_IFCHR, os.makedev(1, 7))
r = ves(*short, "--placements", "myfull")
checks.check(r.returncode == 1, f"--placements into a full device: exit {r.returncode}")
one_line(r, "--placements myfull: write failed: No space left on device", "--placements myfull")
checks.check(kind("myfull") == "char", "the full device stays a device")
for argv in (["validate", scenario], ["run", scenario, "--frames-max", "5", "--json"], ["plugins"]):
    with open(path("myfull"), "w") as full:
        r = ves(*argv, stdout=full)
    checks.check(r.returncode == 1, f"ves {argv[0]} with standard output on a full device: exit {r.returncode}")
    one_line(r, "standard output: write failed", f"ves {argv[0]} > full")

# A symlink is followed: the file it names is written, the link stays.
r = ves(*short, "--placements", "p.csv")
os.symlink("p.csv", path("link.csv"))
os.symlink("nowhere/x.csv", path("dangling.csv"))
r = ves(*short, "--placements", "link.csv")
checks.check(r.returncode in (0, 1) and kind("link.csv") == "link" and os.readlink(path("link.csv")) == "p.csv",
             f"a symlinked output stays a link: {kind('link.csv')} {r.stderr!r}")
checks.check(open(path("p.csv")).readline() == "frame,agent,block,cell_x,cell_y\n", "its target was written")
r = ves(*short, "--placements", "dangling.csv")
checks.check(r.returncode == 2 and kind("dangling.csv") == "link", f"a dangling link is refused, not replaced: {r.returncode}")
one_line(r, "symbolic link to a missing file", "dangling link")

# A user's own file: refused, then replaced with --overwrite; VES's own outputs are replaced by a rerun.
with open(path("mine.csv"), "w") as f:
    f.write("my,data\n")
for option in ("--placements", "--trace", "--snapshot"):
    r = ves(*short, option, "mine.csv")
    checks.check(r.returncode == 2 and open(path("mine.csv")).read() == "my,data\n", f"{option} over a user's file: refused, untouched")
r = ves(*short, "--placements", "mine.csv", "--overwrite")
checks.check(r.returncode in (0, 1) and open(path("mine.csv")).readline().startswith("frame,agent,block"), "--overwrite replaces it")
outputs = ["--placements", "own.csv", "--trace", "own-trace.csv", "--snapshot", "own.png", "--record", "own.mp4"]
first = ves(*short, *outputs)
again = ves(*short, *outputs)
checks.check(first.returncode in (0, 1) and again.returncode == first.returncode and not again.stderr.strip(),
             f"the same command again over VES's own outputs just works: {first.returncode} {again.returncode} {again.stderr!r}")
png = open(path("own.png"), "rb").read()
checks.check(png[:8] == b"\x89PNG\r\n\x1a\n" and b"tEXtSoftware\x00VES" in png[:64], "a VES picture carries its text chunk")
r = ves(*short, "--snapshot", "own.mp4")
checks.check(r.returncode == 2, "a VES film is not taken for a VES picture")
checks.check(open(path("own.mp4"), "rb").read().endswith(b"made by VES") or b"made by VES" in open(path("own.mp4"), "rb").read()[-4096:],
             "a VES film carries its comment")
checks.check(not [n for n in os.listdir(work) if "partial" in n], f"no staging file left: {os.listdir(work)}")

# A full filesystem (a small tmpfs of our own, where the machine allows mounting one).
disk = path("disk")
os.mkdir(disk)
mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", disk], capture_output=True).returncode == 0
if mounted:
    try:
        with open(os.path.join(disk, "filler"), "wb") as f:
            try:
                f.write(b"x" * (240 << 10))
            except OSError:
                pass
        for argv, name in ((["--snapshot", "disk/s.png", "--size", "1024x768"], "s.png"),
                           (["--record", "disk/v.mp4", "--size", "640x480"], "v.mp4"),
                           (["--frames", "disk/frames", "--every", "5"], "frames"),
                           (["--trace", "disk/t.csv"], "t.csv")):
            r = ves(*short, *argv)
            checks.check(r.returncode != 0, f"{argv[0]} into a full filesystem fails: exit {r.returncode}")
            checks.check(len(r.stderr.strip().splitlines()) == 1, f"{argv[0]} full: one line: {r.stderr!r}")
            checks.check(sorted(os.listdir(disk)) == ["filler"], f"{argv[0]} full: nothing left behind: {os.listdir(disk)}")
    finally:
        subprocess.run(["umount", disk])
else:
    print("output_nodes: no tmpfs could be mounted here; the full-filesystem checks were not run")
checks.check(kind("mynull") == "char" and kind("myfull") == "char" and kind("myfifo") == "fifo", "every node is still a node")
subprocess.run(["rm", "-rf", work])
checks.done()
