#!/usr/bin/python3
"""The penetration study's fits over the runs that end buried (docs/reproduction.md, "Two
outcomes on one bed"): a run is buried when its final depth exceeds half the projectile's
diameter. Prints, per diameter, the runs kept, the linear fit's R^2 and the power-law
exponents d = A v^n over 5-65 m/s, v <= 20 m/s and v >= 30 m/s with 95 % Student-t intervals.

    /usr/bin/python3 scripts/penetration_buried.py runs/penetration/sweep.csv
"""
import csv
import sys

import numpy as np
from scipy import stats


def exponent(v, d):
    """n of log d = log A + n log v, with its 95 % half-interval."""
    fit = stats.linregress(np.log(v), np.log(d))
    return fit.slope, stats.t.ppf(0.975, len(v) - 2) * fit.stderr


def main(path):
    rows = list(csv.DictReader(open(path)))
    print("| D | runs | linear R² | n (5-65 m/s) | n (v ≤ 20 m/s) | n (v ≥ 30 m/s) |")
    print("|---|---|---|---|---|---|")
    for diameter in sorted({r["diameter"] for r in rows}, key=float):
        d = float(diameter)
        group = [r for r in rows if r["diameter"] == diameter]
        buried = [r for r in group if float(r["final_depth"]) > 0.5 * d and float(r["max_depth"]) > 0]
        if len(buried) < 4:
            print(f"| {d * 1000:g} mm | buried ({len(buried)} of {len(group)}) | – | – | – | – |")
            continue
        v = np.array([float(r["speed"]) for r in buried])
        depth = np.array([1000 * float(r["max_depth"]) for r in buried])
        cells = [f"{stats.linregress(v, depth).rvalue ** 2:.2f}"]
        for keep in (v > 0, v <= 20, v >= 30):
            if keep.sum() < 4:
                cells.append("–")
                continue
            n, half = exponent(v[keep], depth[keep])
            cells.append(f"{n:.2f} ± {half:.2f}")
        print(f"| {d * 1000:g} mm | buried ({len(buried)} of {len(group)}) | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
