#!/usr/bin/env python3
"""How far an impact moves the bed sideways: each grain's displacement from the run's start
to its end, against its distance from the impact point.

For each run folder, the start is rebuilt by `crater export RUN --state start` (the bed from
the cache named in its summary.json where that file exists, every grain by id) and compared
with final_state.csv. A grain counts if its
centre starts between --depth (in projectile diameters D, default 2 to 8 D) below the bed's
free surface (summary.json's projectile.surface_y), so that neither the crater's ejecta nor
the floor decide the figure. Per band of distance |x0 - x_impact| (bands --band D wide,
default 2 D) it takes, over those grains:
- out: the median outward displacement (x_end - x0) sign(x0 - x_impact) [mm], positive away
  from the impact point;
- up: the median upward displacement y_end - y0 [mm].
Runs given under one label are averaged band by band (the mean of their medians). The reach
of a label is the inner edge of the first band whose outward displacement is below one
mean grain diameter (the grains' mean 2 r), or "beyond" where every band of its box is
above it.

    /usr/bin/python3 scripts/bed_displacement.py [--crater build/crater] \\
        18D=runs/a/seed=1,runs/a/seed=2 40.5D=runs/b/seed=1,runs/b/seed=2
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np


def read_table(path):
    return np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)


def displacement_profile(start, end, x_impact, surface_y, diameter, depth, band):
    """{band's inner edge in D: (out, up, grains)} for the grains of `start` (rows with
    id, kind, x, y) whose centre starts `depth` = (top, bottom) diameters below surface_y,
    displaced to where `end` (the same ids) has them. Lengths in m, out and up in m."""
    grains = start["kind"] == "grain"
    s = start[grains]
    by_id = {int(i): k for k, i in enumerate(end["id"])}
    rows = np.array([by_id[int(i)] for i in s["id"]])
    e = end[rows]
    below = surface_y - s["y"]
    keep = (below >= depth[0] * diameter) & (below < depth[1] * diameter)
    side = np.sign(s["x"] - x_impact)
    distance = np.abs(s["x"] - x_impact) / diameter
    out = (e["x"] - s["x"]) * side
    up = e["y"] - s["y"]
    profile = {}
    edge = 0.0
    while edge < distance.max():
        m = keep & (distance >= edge) & (distance < edge + band)
        if m.sum() > 0:
            profile[edge] = (float(np.median(out[m])), float(np.median(up[m])), int(m.sum()))
        edge += band
    return profile


def mean_profile(profiles):
    """Band by band, the mean of the runs' (out, up) over the runs that have the band."""
    edges = sorted({edge for p in profiles for edge in p})
    mean = {}
    for edge in edges:
        have = [p[edge] for p in profiles if edge in p]
        mean[edge] = (float(np.mean([h[0] for h in have])), float(np.mean([h[1] for h in have])), len(have))
    return mean


def reach(profile, grain_diameter):
    """The inner edge [D] of the first band moved outward by less than a grain diameter."""
    for edge in sorted(profile):
        if profile[edge][0] < grain_diameter:
            return edge
    return None


def run_profile(crater, folder, depth, band):
    summary = json.load(open(os.path.join(folder, "summary.json")))
    p = summary["projectile"]
    with tempfile.TemporaryDirectory() as tmp:
        start_csv = os.path.join(tmp, "start.csv")
        # The bed cache the run used, so that the start is loaded, not prepared again.
        env = dict(os.environ)
        cache_file = (summary.get("bed") or {}).get("cache_file")
        if cache_file and os.path.exists(cache_file):
            env["CRATER_CACHE_DIR"] = os.path.dirname(cache_file)
        subprocess.run([crater, "export", folder, "--state", "start", "--format", "csv", "--out", start_csv],
                       check=True, stdout=subprocess.DEVNULL, env=env)
        start = read_table(start_csv)
    end = read_table(os.path.join(folder, "final_state.csv"))
    projectile = start[start["kind"] == "projectile"]
    diameter = 2.0 * float(projectile["radius"][0])
    grain_diameter = 2.0 * float(np.mean(start["radius"][start["kind"] == "grain"]))
    profile = displacement_profile(start, end, p["impact_x"], p["surface_y"], diameter, depth, band)
    return profile, diameter, grain_diameter, summary["sim_time"]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("cases", nargs="+", help="LABEL=RUN_DIR[,RUN_DIR...]")
    parser.add_argument("--crater", default="build/crater")
    parser.add_argument("--depth", nargs=2, type=float, default=[2.0, 8.0], metavar=("TOP", "BOTTOM"))
    parser.add_argument("--band", type=float, default=2.0)
    args = parser.parse_args(argv)
    results = []
    for case in args.cases:
        label, _, folders = case.partition("=")
        runs = [run_profile(args.crater, f, args.depth, args.band) for f in folders.split(",") if f]
        if not runs:
            sys.exit(f"bed_displacement.py: {case}: no run folders after '='")
        profile = mean_profile([r[0] for r in runs])
        ends = [r[3] for r in runs]
        results.append((label, profile, reach(profile, np.mean([r[2] for r in runs])), len(runs), ends))
    edges = sorted({edge for _, p, _, _, _ in results for edge in p})
    print(f"grains {args.depth[0]:g}-{args.depth[1]:g} D below the surface; out, up: median displacement "
          f"[mm] from start to end, mean over the runs")
    print("| distance [D] | " + " | ".join(f"{label} out / up" for label, *_ in results) + " |")
    print("|---|" + "---|" * len(results))
    for edge in edges:
        cells = [f"{p[edge][0] * 1e3:+.1f} / {p[edge][1] * 1e3:+.1f}" if edge in p else "" for _, p, _, _, _ in results]
        print(f"| {edge:g}-{edge + args.band:g} | " + " | ".join(cells) + " |")
    for label, _, r, n, ends in results:
        where = f"{r:g} D" if r is not None else "beyond its walls"
        print(f"{label}: {n} runs, ending at {1e3 * min(ends):.1f}-{1e3 * max(ends):.1f} ms; "
              f"moved out by less than a grain diameter from {where}")


if __name__ == "__main__":
    main()
