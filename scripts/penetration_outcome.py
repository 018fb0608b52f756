#!/usr/bin/python3
"""Which penetration runs end buried, and how early that is decided (docs/reproduction.md,
"Two outcomes on one bed"). For every run of a penetration sweep at v >= --min-speed it takes
the projectile's velocity at the first row of trajectory.csv --lag seconds or more after its
first contact (rows are output.interval apart), in units of the impact speed v0, and whether
the run ends buried (final depth > D/2). Prints, per diameter, the downward speed -vy/v0 and
the sideways speed |vx|/v0 of each outcome, and the thresholds on -vy/v0 (buried above it)
and on |vx|/v0 (buried below it) that best separate the two outcomes, each with the runs it
misclassifies.

    /usr/bin/python3 scripts/penetration_outcome.py runs/penetration [--lag 2e-4] [--min-speed 20]
"""
import argparse
import csv
import json
import os

import numpy as np


def velocity_after(trajectory, time):
    """(t, vx, vy) [s, m/s] at the first row of a trajectory table (t, x, y, vx, vy, ...) at or
    after `time` [s]; None when the table ends before it. The rows are output.interval apart,
    so t can lie up to one interval after `time`."""
    k = int(np.searchsorted(trajectory[:, 0], time))
    return None if k >= len(trajectory) else tuple(float(trajectory[k, c]) for c in (0, 3, 4))


def best_threshold(values, buried, buried_above=True):
    """The threshold c that best predicts buried = (value > c), or buried = (value < c) with
    buried_above=False: the midpoint between two sorted neighbours with the fewest misclassified
    runs (ties: the lowest c). Returns (c, errors)."""
    x = np.asarray(values, dtype=float)
    b = np.asarray(buried, dtype=bool)
    s = np.sort(x)
    candidates = np.concatenate([[s[0] - 1.0], (s[:-1] + s[1:]) / 2.0, [s[-1] + 1.0]])
    predicted = (lambda c: x > c) if buried_above else (lambda c: x < c)
    errors = [int(np.sum(predicted(c) != b)) for c in candidates]
    k = int(np.argmin(errors))
    return float(candidates[k]), errors[k]


def read_runs(sweep_dir, lag, min_speed):
    """One dict per finished run of the sweep at v >= min_speed: D [m], v0, seed, buried, and the
    velocity at the first trajectory row `lag` or more after first contact (`after` [s] past
    it) in units of v0."""
    rows = []
    with open(os.path.join(sweep_dir, "sweep.csv")) as table:
        for r in csv.DictReader(table):
            if r["status"] != "done" or float(r["speed"]) < min_speed:
                continue
            folder = os.path.join(sweep_dir, "runs", r["run"])
            summary = json.load(open(os.path.join(folder, "summary.json")))["projectile"]
            trajectory = np.loadtxt(os.path.join(folder, "trajectory.csv"), delimiter=",",
                                    skiprows=1)
            sample = velocity_after(trajectory, summary["impact_time"] + lag)
            if sample is None:
                continue
            t, vx, vy = sample
            d, v0 = float(r["diameter"]), float(r["speed"])
            rows.append({"D": d, "v0": v0, "seed": r["seed"],
                         "buried": float(r["final_depth"]) > 0.5 * d,
                         "after": t - summary["impact_time"], "vx": abs(vx) / v0, "down": -vy / v0})
    return rows


def span(values):
    return f"{np.median(values):.3f} [{min(values):.3f}, {max(values):.3f}]" if values else "–"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep_dir")
    parser.add_argument("--lag", type=float, default=2e-4, help="time after first contact [s]")
    parser.add_argument("--min-speed", type=float, default=20.0, help="least impact speed [m/s]")
    args = parser.parse_args()
    rows = read_runs(args.sweep_dir, args.lag, args.min_speed)
    after = [r["after"] * 1e3 for r in rows]
    print(f"velocity at the first stored sample {args.lag * 1e3:g} ms or more after first contact "
          f"({min(after):.3f}-{max(after):.3f} ms after it), runs at v >= {args.min_speed:g} m/s; "
          "median [range] in units of the impact speed")
    print("| D | runs | buried | -vy/v0 buried | -vy/v0 not buried | \\|vx\\|/v0 buried | "
          "\\|vx\\|/v0 not buried | threshold on -vy/v0, misclassified | "
          "threshold on \\|vx\\|/v0, misclassified |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in sorted({r["D"] for r in rows}):
        g = [r for r in rows if r["D"] == d]
        yes = [r for r in g if r["buried"]]
        no = [r for r in g if not r["buried"]]
        buried = [r["buried"] for r in g]
        c_down, errors_down = best_threshold([r["down"] for r in g], buried)
        c_side, errors_side = best_threshold([r["vx"] for r in g], buried, buried_above=False)
        print(f"| {d * 1e3:g} mm | {len(g)} | {len(yes)} | {span([r['down'] for r in yes])} | "
              f"{span([r['down'] for r in no])} | {span([r['vx'] for r in yes])} | "
              f"{span([r['vx'] for r in no])} | {c_down:.3f}, {errors_down} | "
              f"{c_side:.3f}, {errors_side} |")


if __name__ == "__main__":
    main()
