"""Rendering from ves run, with DISPLAY unset: a 640x480 snapshot, a PNG sequence and an
H.264 video with the expected number of frames (ffprobe), and placements identical
with and without rendering for the same seed."""
import filecmp
import json
import os
import re
import struct
import subprocess
import tempfile

from common import Checks, args, run

a = args()
scenario = os.path.join(a.source, "xml/scenarios/thesis-testcase.xml")
checks = Checks("render_outputs")
tmp = tempfile.mkdtemp(prefix="ves-render-")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">II", head[16:24]) if head[:8] == b"\x89PNG\r\n\x1a\n" else None


plain = os.path.join(tmp, "plain.csv")
r = run(a.ves, "run", scenario, "--seed", "5", "--placements", plain, "--json")
checks.check(r.returncode == 0, f"plain run: {r.stderr}")
frames = json.loads(r.stdout)["frames"] if r.returncode == 0 else 0

shown = os.path.join(tmp, "shown.csv")
snap = os.path.join(tmp, "final.png")
video = os.path.join(tmp, "run.mp4")
seq = os.path.join(tmp, "frames")
r = run(a.ves, "run", scenario, "--seed", "5", "--placements", shown, "--snapshot", snap, "--camera", "top",
        "--record", video, "--frames", seq, "--every", "50", "--overlay", "dataline,rays,forces", "--json")
checks.check(r.returncode == 0, f"rendered run: {r.stderr}")
checks.check(filecmp.cmp(plain, shown, shallow=False), "placements identical with and without rendering")
checks.check(png_size(snap) == (640, 480), f"snapshot is a 640x480 PNG: {png_size(snap)}")
expected = frames // 50
pngs = sorted(os.listdir(seq)) if os.path.isdir(seq) else []
checks.check(len(pngs) == expected, f"{len(pngs)} PNGs in the sequence, want {expected}")
checks.check(all(png_size(os.path.join(seq, p)) == (640, 480) for p in pngs), "every PNG is 640x480")
probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=nb_read_frames,codec_name,width,height", "-of", "json", video], capture_output=True, text=True)
checks.check(probe.returncode == 0, f"ffprobe reads the video: {probe.stderr}")
if probe.returncode == 0:
    st = json.loads(probe.stdout)["streams"][0]
    checks.check(int(st["nb_read_frames"]) == expected, f"video has {st['nb_read_frames']} frames, want {expected}")
    checks.check(st["codec_name"] == "h264" and (st["width"], st["height"]) == (640, 480), f"H.264 640x480: {st}")

big = os.path.join(tmp, "big.png")
r = run(a.ves, "run", scenario, "--set", "agents.count=2", "--frames-max", "100", "--snapshot", big, "--size", "1280x720",
        "--camera", "perspective")
checks.check(png_size(big) == (1280, 720), f"--size 1280x720 perspective: {png_size(big)} {r.stderr}")

# A scenario's <render> sets the defaults; the command line overrides each.
text = open(scenario).read()
with_render = os.path.join(tmp, "with-render.xml")
open(with_render, "w").write(text.replace("</scenario>", '  <render camera="perspective:az=90,el=30" width="320" height="200" '
                                      'overlays="legend,ids" msaa="0" shadows="false"/>\n</scenario>'))
for extra, size in [([], (320, 200)), (["--size", "160x100"], (160, 100))]:
    out = os.path.join(tmp, f"render-{size[0]}.png")
    r = run(a.ves, "run", with_render, "--frames-max", "30", "--snapshot", out, *extra)
    checks.check(r.returncode in (0, 1) and png_size(out) == size, f"<render> defaults {extra}: {png_size(out)} {r.stderr}")
bad_render = os.path.join(tmp, "bad-render.xml")
open(bad_render, "w").write(open(with_render).read().replace('overlays="legend,ids"', 'overlays="smoke"'))
r = run(a.ves, "run", bad_render, "--frames-max", "30", "--snapshot", os.path.join(tmp, "never.png"))
checks.check(r.returncode == 2 and "bad-render.xml:" in r.stderr and "smoke" in r.stderr and not os.path.exists(os.path.join(tmp, "never.png")),
             f"a bad <render> names its file and line: {r.stderr}")

for bad, what in [(["--camera", "sideways"], "camera"), (["--size", "12x"], "--size"), (["--overlay", "smoke"], "overlay"),
                  (["--camera", "follow:99"], "only 24 agents"), (["--msaa", "3"], "msaa"), (["--shadows", "maybe"], "--shadows"),
                  (["--camera", "perspective:el=0"], "el must be")]:
    out = os.path.join(tmp, "bad.png")
    r = run(a.ves, "run", scenario, "--snapshot", out, *bad)
    checks.check(r.returncode == 2 and what in r.stderr and len(r.stderr.strip().splitlines()) == 1, f"{bad}: {r.stderr}")
    checks.check(not os.path.exists(out) and not any(f.startswith("bad.png") for f in os.listdir(tmp)), f"{bad}: no file")
# The render benchmark says, case by case, what share of each picture it
# redrew and what whole pictures give (figures not judged: not a timed test).
r = run(a.ves, "bench", "render", "--frames", "4")
cases = [l for l in r.stdout.splitlines() if "% of each" in l]
checks.check(r.returncode == 0 and len(cases) == 7, f"bench render: seven cases: {r.stdout} {r.stderr}")
for line in cases:
    m = re.search(r"([0-9]+) frames/s  \(redrawing ([0-9]+) % of each; whole pictures ([0-9]+) frames/s(; [0-9]+ % of the shadow map)?\)", line)
    checks.check(m is not None and 0 <= int(m.group(2)) <= 100 and int(m.group(1)) > 0 and int(m.group(3)) > 0,
                 f"bench render line: {line}")
checks.done()
