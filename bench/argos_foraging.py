"""ARGoS's foraging experiment and VES's rebuild of it, side by side on this
machine: N seeds each, the same robot count, food collected and robots
walking tick by tick. ARGoS runs as its users run it (argos3 -z -c on a copy
of experiments/foraging.argos with length and seed set); VES runs
xml/scenarios/foraging.xml with --series. Needs the peer built
(../shared/peers/argos/build.sh PREFIX). Prints a table; --json writes the
curves for a picture.

  /usr/bin/python3 bench/argos_foraging.py --argos /tmp/argos-peer --ves build/bin/ves --seeds 20 [--robots 20]
"""
import argparse
import concurrent.futures
import csv
import json
import os
import re
import statistics
import subprocess
import tempfile

p = argparse.ArgumentParser()
p.add_argument("--argos", required=True, help="the peer's prefix (build.sh's argument)")
p.add_argument("--ves", required=True)
p.add_argument("--scenario", default=os.path.join(os.path.dirname(__file__), "..", "xml/scenarios/foraging.xml"))
p.add_argument("--seeds", type=int, default=20)
p.add_argument("--robots", type=int, default=20)
p.add_argument("--ticks", type=int, default=5000)
p.add_argument("--jobs", type=int, default=2)
p.add_argument("--json", help="write both sides' mean curves here")
a = p.parse_args()

examples = os.path.join(a.argos, "examples")
env = dict(os.environ)
env["PATH"] = os.path.join(a.argos, "prefix/bin") + ":" + env.get("PATH", "")
env["LD_LIBRARY_PATH"] = os.path.join(a.argos, "prefix/lib/argos3") + ":" + env.get("LD_LIBRARY_PATH", "")
env["ARGOS_PLUGIN_PATH"] = os.path.join(a.argos, "prefix/lib/argos3")
work = tempfile.mkdtemp(prefix="ves-argos-foraging-")
original = open(os.path.join(examples, "experiments/foraging.argos")).read()


def argos(seed):
    """foraging.txt per tick: clock, walking, resting, collected, energy."""
    out = os.path.join(work, f"argos-{seed}.txt")
    text = original.replace('length="0"', f'length="{a.ticks // 10}"')
    text = re.sub(r'random_seed="\d+"', f'random_seed="{seed}"', text)
    text = text.replace('output="foraging.txt"', f'output="{out}"')
    text = re.sub(r'(<entity quantity=")\d+(")', rf'\g<1>{a.robots}\2', text)
    path = os.path.join(examples, "experiments", f".ves-side-{os.getpid()}-{seed}.argos")
    with open(path, "w") as f:
        f.write(text)
    try:
        subprocess.run(["argos3", "-z", "-c", path], cwd=examples, env=env, check=True, capture_output=True)
    finally:
        os.remove(path)
    rows = {}
    for line in open(out):
        f = line.split()
        if len(f) >= 4 and f[0].isdigit():
            rows[int(f[0])] = (int(f[1]), int(f[3]))
    return rows


def ves(seed):
    out = os.path.join(work, f"ves-{seed}.csv")
    subprocess.run([a.ves, "run", a.scenario, "--seed", str(seed), "--frames-max", str(a.ticks), "--set", f"agents.count={a.robots}",
                    "--series", out, "--threads", "1"], check=True, capture_output=True)
    rows = {}
    for r in csv.DictReader(open(out)):
        rows[int(r["frame"])] = (int(float(r["walking"])), int(float(r["food_collected"])))
    return rows


def runs(f):
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        return list(pool.map(f, range(1, a.seeds + 1)))


sides = {"ARGoS": runs(argos), "VES": runs(ves)}


def at(rows, tick, k):
    return rows[tick][k] if tick in rows else float("nan")


def mean_sd(xs):
    return statistics.mean(xs), (statistics.stdev(xs) if len(xs) > 1 else 0.0)


print(f"foraging, {a.robots} robots, {a.seeds} seeds each; ARGoS {a.argos}, VES {a.ves} ({os.path.basename(a.scenario)})")
print("food: mean collected at t, within 10 % of ARGoS's at 100, 300 and 500 s; walking: mean over the 100 s up to t,")
print("within 15 % of ARGoS's or within the standard error of ARGoS's mean, whichever is larger")
print(f"{'t (s)':>6} | {'ARGoS food (SD)':>16} | {'VES food (SD)':>16} | {'VES/ARGoS':>9} | {'ARGoS walking (SE)':>18} | "
      f"{'VES walking':>11} | VES/ARGoS | meets")
curves = {}
for side, rs in sides.items():
    curves[side] = {"food": [statistics.mean(at(r, t, 1) for r in rs) for t in range(1, a.ticks + 1)],
                    "walking": [statistics.mean(at(r, t, 0) for r in rs) for t in range(1, a.ticks + 1)]}
missed = 0
for t in range(1000, a.ticks + 1, 1000):
    fa, sa = mean_sd([at(r, t, 1) for r in sides["ARGoS"]])
    fv, sv = mean_sd([at(r, t, 1) for r in sides["VES"]])
    window = range(t - 999, t + 1)  # the 100 s up to t
    wa, wsd = mean_sd([statistics.mean(at(r, k, 0) for k in window) for r in sides["ARGoS"]])
    wse = wsd / len(sides["ARGoS"]) ** 0.5
    wv = statistics.mean(statistics.mean(at(r, k, 0) for k in window) for r in sides["VES"])
    food_ok = t // 10 not in (100, 300, 500) or abs(fv - fa) <= 0.1 * fa
    walk_ok = abs(wv - wa) <= max(0.15 * wa, wse)
    missed += not (food_ok and walk_ok)
    print(f"{t // 10:>6} | {fa:9.1f} ({sa:4.1f}) | {fv:9.1f} ({sv:4.1f}) | {fv / fa if fa else float('nan'):9.2f} | "
          f"{wa:11.1f} ({wse:4.2f}) | {wv:11.1f} | {wv / wa if wa else float('nan'):9.2f} | "
          f"{'yes' if food_ok and walk_ok else 'no: ' + ('food' if not food_ok else 'walking')}")
print(f"{'all windows meet the bounds' if not missed else f'{missed} of {a.ticks // 1000} windows miss'}")
if a.json:
    with open(a.json, "w") as f:
        json.dump({"robots": a.robots, "seeds": a.seeds, "curves": curves}, f)
