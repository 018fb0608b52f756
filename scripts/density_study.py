#!/usr/bin/python3
"""The projectile-density study (docs/reproduction.md, "Projectile density"): the depths of
the glass and steel disks of scenes/reproduction/density_sweep.yaml paired by bed seed and
speed, how often each leaves the bed, and the exponent n of depth ~ (rho_p / rho_grain)^n
with its 95 % Student-t interval (scripts/sweep_stats.py, paired_log_exponent), beside the
exponents that Poncelet drag (n = 1) and Uehara et al. 2003 (n = 1/2) predict, and Uehara's
depth itself.

A run is "buried" when its final depth exceeds half the diameter, "out" when its final
depth is negative (the disk's lowest point above the free surface).

    /usr/bin/python3 scripts/density_study.py runs/density/sweep.csv
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_stats as st  # noqa: E402

G = 9.81                    # m/s^2
MU = 0.5                    # the scenes' contact friction, standing in for Uehara's tan(repose)
PACKING = 0.81              # the primary bed's bulk packing fraction (bed.structure)


def uehara_depth(rho_ratio, diameter, speed):
    """Uehara et al. 2003: d = 0.14 / mu (rho_p / rho_b)^(1/2) D^(2/3) H^(1/3), H = h + d the
    total drop distance, h = v^2 / 2g, rho_b = PACKING rho_grain the bed's bulk density;
    solved for d by fixed-point iteration [m]."""
    h = speed ** 2 / (2 * G)
    d = 0.0
    for _ in range(50):
        d = 0.14 / MU * math.sqrt(rho_ratio / PACKING) * diameter ** (2 / 3) * (h + d) ** (1 / 3)
    return d


def f(row, key):
    return float(row[key]) if row.get(key, "") not in ("", "null", "nan") else float("nan")


def main(path):
    rows = [r for r in csv.DictReader(open(path)) if r["status"] == "done"]
    densities = sorted({r["density"] for r in rows}, key=float)
    speeds = sorted({r["speed"] for r in rows}, key=float)
    seeds = sorted({r["seed"] for r in rows}, key=float)
    lo, hi = densities[0], densities[-1]
    rho_grain = 2500.0
    diameter = 6.0e-3
    at = {(r["density"], r["speed"], r["seed"]): r for r in rows}

    print("Runs: max / final depth [mm] (s: came to rest; floor: distance of the deepest "
          "point above the floor [mm])\n")
    print(f"| speed | seed | {lo}: max / final | {hi}: max / final | {hi}: floor |")
    print("|---|---|---|---|---|")
    for v in speeds:
        for s in seeds:
            cells = []
            for rho in (lo, hi):
                r = at.get((rho, v, s))
                if r is None:
                    cells.append("–")
                    continue
                rest = " s" if r["stopped"] in ("true", "1", "True") else ""
                cells.append(f"{1e3 * f(r, 'max_depth'):.1f} / {1e3 * f(r, 'final_depth'):.1f}{rest}")
            r = at.get((hi, v, s))
            floor = f"{1e3 * (f(r, 'surface_y') - f(r, 'max_depth')):.1f}" if r else "–"
            print(f"| {v} | {s} | {cells[0]} | {cells[1]} | {floor} |")

    print("\nOutcomes per density: buried (final depth > D/2) / out (final depth < 0) / runs\n")
    print("| density | buried | out | runs |")
    print("|---|---|---|---|")
    for rho in densities:
        sub = [r for r in rows if r["density"] == rho]
        buried = sum(f(r, "final_depth") > 0.5 * diameter for r in sub)
        out = sum(f(r, "final_depth") < 0 for r in sub)
        print(f"| {rho} | {buried} | {out} | {len(sub)} |")

    ratio = float(hi) / float(lo)
    print(f"\nExponent n of depth ~ (rho_p/rho_grain)^n from the pairs ({lo} -> {hi}, ratio "
          f"{ratio:.3f}); mean [95 % interval], pairs used (both depths > 0)\n")
    print("| speed | n, max depth | n, final depth (both buried) | n, depth 5 ms after impact | "
          "Uehara depth [mm], lo / hi | measured mean max depth [mm], lo / hi |")
    print("|---|---|---|---|---|---|")

    def pairs(key, speed_set, buried_only=False):
        ref, oth = [], []
        for v in speed_set:
            for s in seeds:
                a, b = at.get((lo, v, s)), at.get((hi, v, s))
                if a is None or b is None:
                    continue
                x, y = f(a, key), f(b, key)
                if buried_only and not (f(a, "final_depth") > 0.5 * diameter
                                        and f(b, "final_depth") > 0.5 * diameter):
                    continue
                ref.append(x)
                oth.append(y)
        return ref, oth

    def fmt(p):
        if p["n"] < 2:
            return f"– ({p['n']} pairs)"
        return f"{p['mean']:.2f} [{p['low']:.2f}, {p['high']:.2f}] ({p['n']})"

    for label, speed_set in [(v, [v]) for v in speeds] + [("all", speeds)]:
        cells = [fmt(st.paired_log_exponent(float(lo), float(hi), *pairs("max_depth", speed_set))),
                 fmt(st.paired_log_exponent(float(lo), float(hi), *pairs("final_depth", speed_set, True))),
                 fmt(st.paired_log_exponent(float(lo), float(hi), *pairs("depth_at_0.005", speed_set)))]
        if label == "all":
            cells += ["–", "–"]
        else:
            v = float(label)
            ue = [1e3 * uehara_depth(float(rho) / rho_grain, diameter, v) for rho in (lo, hi)]
            means = [st.mean_se([1e3 * f(r, "max_depth") for r in rows
                                 if r["density"] == rho and r["speed"] == label])[0] for rho in (lo, hi)]
            cells += [f"{ue[0]:.1f} / {ue[1]:.1f}", f"{means[0]:.1f} / {means[1]:.1f}"]
        print(f"| {label} | " + " | ".join(cells) + " |")
    # The pairs of one seed share a bed, so the pooled row counts each bed three times; the
    # per-bed means (one n per seed, averaged over the speeds) give the conservative interval.
    per_bed = []
    for s in seeds:
        p = st.paired_log_exponent(float(lo), float(hi), *[
            [f(at[(rho, v, s)], "max_depth") for v in speeds if (lo, v, s) in at and (hi, v, s) in at]
            for rho in (lo, hi)])
        per_bed.append(p["mean"])
    m, se, k = st.mean_se(per_bed)
    half = st.t975(k - 1) * se if k > 1 else float("nan")
    print(f"| all, one n per bed (max depth) | {m:.2f} [{m - half:.2f}, {m + half:.2f}] ({k} beds: "
          + ", ".join(f"{x:.2f}" for x in per_bed) + ") | – | – | – | – |")
    print("\nExpected: Poncelet drag m v' = -(F0 + c v^2) with F0, c set by the bed and D gives "
          "d = (m/2c) ln(1 + c v^2/F0), d ~ m ~ rho_p: n = 1; Uehara et al. 2003: n = 1/2.")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "runs/density/sweep.csv")
