#!/usr/bin/env python3
"""What stepping a world through the `ves` module costs over `ves run`: the
thesis case (one core, --threads 1) run to completion both ways, the Python
side in chunks of 100 frames (ves.Simulation.step(100) in a loop, reading
sim.completed between chunks), each in a fresh process. Alternates the two, REPS times each, and
prints frames/s of each run and the median of the ratio. Scenario loading is
left out on both sides (ves run's wall_seconds counts only the frames).
    PYTHONPATH=build/python python3 bench/python_overhead.py build/bin/ves xml/scenarios/thesis-testcase.xml [SEED] [REPS]"""
import json
import statistics
import subprocess
import sys


cli, scenario = sys.argv[1], sys.argv[2]
seed = int(sys.argv[3]) if len(sys.argv) > 3 else 2
reps = int(sys.argv[4]) if len(sys.argv) > 4 else 5
# The Python side runs in a fresh interpreter each time too: a warm process
# reuses its heap and would be flattered by the fresh ves process's page faults.
STEP = r"""
import sys, time, ves
sim = ves.Simulation(sys.argv[1], seed=int(sys.argv[2]), threads=1)
t = time.perf_counter()
while not sim.completed and sim.frame < sim.frames_max:
    sim.step(100)
print(sim.frame, time.perf_counter() - t)
"""
ratios = []
for rep in range(reps):
    j = json.loads(subprocess.run([cli, "run", scenario, "--json", "--seed", str(seed), "--threads", "1"],
                                  capture_output=True, text=True, check=True).stdout)
    out = subprocess.run([sys.executable, "-c", STEP, scenario, str(seed)], capture_output=True, text=True, check=True).stdout.split()
    frames, python_s = int(out[0]), float(out[1])
    assert frames == j["frames"], (frames, j["frames"])
    ratios.append(python_s / j["wall_seconds"])
    print(f"run {rep + 1}: {j['frames']} frames; ves run {j['frames'] / j['wall_seconds']:,.0f} frames/s, "
          f"Python in chunks of 100 {frames / python_s:,.0f} frames/s (ratio {ratios[-1]:.3f})")
print(f"median cost of Python over ves run: {100 * (statistics.median(ratios) - 1):+.1f} %")
