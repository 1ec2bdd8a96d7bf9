"""The curves bench/argos_foraging.py --json wrote (one file per robot count),
food collected and robots walking against time, ARGoS and VES on one picture.

  /usr/bin/python3 bench/argos_foraging_plot.py OUT.png side8.json side20.json side40.json
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, files = sys.argv[1], sys.argv[2:]
fig, (food, walking) = plt.subplots(1, 2, figsize=(11, 4.2))
for path, shade in zip(files, ("0.65", "0.4", "0.0")):
    d = json.load(open(path))
    for side, style in (("ARGoS", "-"), ("VES", "--")):
        c = d["curves"][side]
        t = [k / 10 for k in range(1, len(c["food"]) + 1)]
        food.plot(t, c["food"], style, color=shade, label=f"{side}, {d['robots']} robots")
        walking.plot(t, c["walking"], style, color=shade, label=f"{side}, {d['robots']} robots", linewidth=0.8)
food.set(xlabel="time (s)", ylabel="food collected (mean of %d seeds)" % d["seeds"], title="Food collected")
walking.set(xlabel="time (s)", ylabel="robots walking (mean)", title="Robots walking")
food.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out, dpi=110)
