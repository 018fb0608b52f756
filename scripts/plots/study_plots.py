#!/usr/bin/env python3
"""Plots of `crater study`: work-precision (error against wall time) and the stability map.

usage: study_plots.py convergence|stability DIR
Reads the CSV tables the study wrote into DIR and writes PNGs beside them. Called by
crater itself; needs matplotlib (Debian: python3-matplotlib).
"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    ("velocity_verlet", "on"): dict(color="tab:blue", marker="o", ls="-"),
    ("velocity_verlet", "off"): dict(color="tab:blue", marker="o", ls="--", mfc="none"),
    ("symplectic_euler", "on"): dict(color="tab:red", marker="s", ls="-"),
    ("symplectic_euler", "off"): dict(color="tab:red", marker="s", ls="--", mfc="none"),
}


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def label_dt(ax, xs, ys, fractions):
    for x, y, f in zip(xs, ys, fractions):
        if y > 0 and math.isfinite(y):
            ax.annotate(f"1/{round(1 / f):d}", (x, y), textcoords="offset points", xytext=(3, 3),
                        fontsize=6, color="0.3")


def convergence(d):
    table = rows(d / "collisions.csv")
    measures = [("restitution_rms", "restitution"), ("overlap_time_rms", "overlap time"),
                ("rebound_angle_rms", "rebound angle"), ("spin_rms", "spin (oblique)")]
    fig, axes = plt.subplots(2, 2, figsize=(9, 7), constrained_layout=True)
    for ax, (key, title) in zip(axes.flat, measures):
        for (integ, onset), style in STYLE.items():
            pts = [r for r in table if r["integrator"] == integ and r["onset_correction"] == onset]
            xs = [num(r["wall_s"]) for r in pts]
            ys = [abs(num(r[key])) for r in pts]
            ax.loglog(xs, ys, label=f"{integ.replace('_', ' ')}, onset corr. {onset}", ms=4, **style)
            if onset == "on":
                label_dt(ax, xs, ys, [num(r["dt_fraction"]) for r in pts])
        ax.set_title(f"{title}: rms relative error")
        ax.set_xlabel("wall time, 8 onset phases x 2 impacts [s]")
        ax.set_ylabel("relative error")
        ax.grid(True, which="both", lw=0.3)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("closed-form collisions: error against run time (labels: dt / t_c)")
    fig.savefig(d / "convergence_collisions.png", dpi=90)
    plt.close(fig)

    ladder = d / "bed_ladder.csv"
    if not ladder.exists():
        return
    table = rows(ladder)
    seeds = [r for r in rows(d / "bed_seeds.csv") if r["status"] == "done"]
    band_f = min(num(r["dt_fraction"]) for r in seeds) if seeds else math.nan
    seeds = [r for r in seeds if num(r["dt_fraction"]) == band_f]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), constrained_layout=True)
    for ax, key, title in ((axes[0], "max_depth", "max depth"), (axes[1], "final_depth", "final depth")):
        values = [num(r[key]) for r in seeds]
        if len(values) >= 2:
            mean = sum(values) / len(values)
            std = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))
            ax.axhspan(1e-6, std * 1e3, color="0.85", label=f"seed-to-seed std ({len(values)} beds)")
            ax.axhline(std * 1e3, color="0.5", lw=0.8)
        for integ, style in (("velocity_verlet", STYLE[("velocity_verlet", "on")]),
                             ("symplectic_euler", STYLE[("symplectic_euler", "on")])):
            pts = [r for r in table if r["integrator"] == integ and r["status"] == "done"][:-1]
            xs = [num(r["wall_s"]) for r in pts]
            ys = [abs(num(r[key + "_error"])) * 1e3 for r in pts]
            ax.loglog(xs, ys, label=integ.replace("_", " "), ms=4, **style)
            label_dt(ax, xs, ys, [num(r["dt_fraction"]) for r in pts])
        shifts = d / "bed_shifts.csv"
        if shifts.exists():
            all_seeds = [r for r in rows(d / "bed_seeds.csv") if r["status"] == "done"]
            pts = rows(shifts)
            xs, ys, es, fs = [], [], [], []
            for r in pts:
                f = num(r["dt_fraction"])
                walls = [num(s["wall_s"]) for s in all_seeds if num(s["dt_fraction"]) == f]
                xs.append(sum(walls) / max(1, len(walls)))
                ys.append(abs(num(r[key + "_shift"])) * 1e3)
                es.append(num(r[key + "_shift_stderr"]) * 1e3)
                fs.append(f)
            ax.errorbar(xs, ys, yerr=es, color="tab:green", marker="D", ms=4, ls=":", capsize=2,
                        label="VV: mean shift from the band's dt over the beds (+- s.e.)")
            label_dt(ax, xs, ys, fs)
        ax.set_title(f"bed impact, {title}: against the smallest-dt run", fontsize=10)
        ax.set_xlabel("wall time of the impact [s]")
        ax.set_ylabel("|error| [mm]")
        ax.set_ylim(1e-2, 5.0)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=6, loc="upper right")
    fig.savefig(d / "convergence_bed.png", dpi=90)
    plt.close(fig)


OUTCOMES = {"stable": ("tab:green", "o"), "inaccurate": ("gold", "D"),
            "overlap": ("tab:orange", "^"), "unstable": ("tab:purple", "v"),
            "blow-up": ("tab:red", "x")}


def stability(d):
    table = rows(d / "stability.csv")
    kns = sorted({num(r["kn"]) for r in table})
    fig, axes = plt.subplots(1, len(kns), figsize=(2.6 * len(kns) + 1, 3.8), sharey=True,
                             constrained_layout=True)
    if len(kns) == 1:
        axes = [axes]
    for ax, kn in zip(axes, kns):
        pts = [r for r in table if num(r["kn"]) == kn]
        for outcome, (colour, marker) in OUTCOMES.items():
            sel = [r for r in pts if r["outcome"] == outcome]
            ax.scatter([num(r["speed"]) for r in sel], [num(r["dt_fraction"]) for r in sel], c=colour,
                       marker=marker, s=28, label=outcome)
        limit = num(pts[0]["core_limit_fraction"])
        ax.axhline(limit, color="k", lw=0.8, ls="--", label="core refusal limit")
        ax.axhline(0.02, color="tab:blue", lw=0.8, ls=":", label="automatic dt (t_c/50)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"k_n = {kn:.0e} N/m", fontsize=9)
        ax.set_xlabel("impact speed [m/s]")
        ax.grid(True, which="both", lw=0.3)
    axes[0].set_ylabel("dt / t_c")
    axes[-1].legend(fontsize=7, loc="lower right")
    fig.suptitle("stability map: projectile on a pile (overlap: > 0.1 of a radius)")
    fig.savefig(d / "stability_map.png", dpi=80)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("convergence", "stability"):
        sys.exit(__doc__)
    {"convergence": convergence, "stability": stability}[sys.argv[1]](Path(sys.argv[2]))
