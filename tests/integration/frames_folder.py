"""ves run --frames DIR never deletes what VES did not make: a new folder (with
or without a trailing slash) or an empty one is written; a folder with other
files is refused unless --overwrite, which replaces only frame-*.png files; a
failed run leaves the folder as it was (or not at all, if VES made it)."""
import os
import tempfile

from common import Checks, args, run

a = args()
checks = Checks("frames_folder")
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
tmp = tempfile.mkdtemp(prefix="ves-frames-")


def frames(folder, *extra, frames_max="20"):
    return run(a.ves, "run", scenario, "--frames-max", frames_max, "--every", "10", "--size", "64x48", "--frames", folder, *extra)


def listing(folder):
    return sorted(os.listdir(folder)) if os.path.isdir(folder) else None


new = os.path.join(tmp, "new") + "/"  # the README's own form, with a trailing slash
r = frames(new)
checks.check(r.returncode == 0 and listing(new) == ["frame-00000010.png", "frame-00000020.png"],
             f"a new folder named with a trailing slash gets the frames: {r.stderr} {listing(new)}")
empty = os.path.join(tmp, "empty")
os.mkdir(empty)
r = frames(empty)
checks.check(listing(empty) == ["frame-00000010.png", "frame-00000020.png"], f"an empty folder gets the frames: {listing(empty)}")

r = frames(empty)
checks.check(r.returncode == 2 and "--overwrite" in r.stderr, f"a folder with frames in it is refused: {r.stderr}")
with open(os.path.join(empty, "notes.txt"), "w") as f:
    f.write("mine")
with open(os.path.join(empty, "frame-mine.png"), "w") as f:
    f.write("not a VES frame name")
r = frames(empty, "--overwrite", frames_max="10")
checks.check(r.returncode == 0 and listing(empty) == ["frame-00000010.png", "frame-mine.png", "notes.txt"],
             f"--overwrite replaces only VES's frame files: {listing(empty)}")
checks.check(open(os.path.join(empty, "notes.txt")).read() == "mine", "the user's file is untouched")

# A run that fails after the frames began: nothing of it is left.
made = os.path.join(tmp, "made")
r = run(a.ves, "run", scenario, "--frames-max", "10", "--size", "64x48", "--frames", made, "--record",
        os.path.join(tmp, "no-such-folder", "v.mp4"))
checks.check(r.returncode == 2 and listing(made) is None, f"a refused run makes no folder: {listing(made)}")
here = run(a.ves, "run", scenario, "--frames-max", "10", "--frames", ".")
checks.check(here.returncode == 2 and "not empty" in here.stderr, f"--frames . in a non-empty working folder is refused: {here.stderr}")
checks.done()
