#!/usr/bin/env python3
"""A parameter study in a few lines: mean frames to completion of the thesis
case for several agent counts, a few seeds each, plotted with matplotlib.
    PYTHONPATH=build/python python3 parameter_study.py SCENARIO [OUT.png]"""
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import ves  # noqa: E402

scenario = sys.argv[1]
out = sys.argv[2] if len(sys.argv) > 2 else "parameter-study.png"
counts, means = [1, 2, 4, 8, 16], []
for n in counts:
    frames = []
    for seed in range(1, 4):
        sim = ves.Simulation(scenario, seed=seed, set={"agents.count": n})
        while not sim.completed and sim.frame < sim.frames_max:
            sim.step(100)  # in chunks: look at sim.poses or sim.state() in between
        frames.append(sim.frame)
    means.append(statistics.mean(frames))
    print(f"{n:2d} agents: {means[-1]:8.0f} frames (seeds 1-3)")
plt.plot(counts, means, "o-")
plt.xlabel("number of agents")
plt.ylabel("mean time to completion (frames)")
plt.savefig(out, dpi=80)
print("wrote", out)
