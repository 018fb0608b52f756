#!/usr/bin/env python3
"""The slow phase of a penetration run: bed kinetic energy, resistance force and depth.

Reads the run folders of scripts/slow_phase.sh (runs/slow_phase/v<speed>_e<restitution>),
draws media/reproduction/slow_phase.png (rows: bed kinetic energy [J], log scale; the
projectile's resistance force in units of its weight m g; depth [mm]; a column per speed,
a colour per restitution e) and prints one table row per run.

Quantities (SI units in the files, mm and ms in the table):
- bed kinetic energy E_bed = (kinetic + rotational of energy.csv, which count every body)
  - (1/2 m |v|^2 + 1/2 I omega^2 of the projectile, from trajectory.csv), with the disk's
  m = rho pi r^2 thickness and I = m r^2 / 2 from scene.yaml;
- resistance force R, the vertical force of the bed on the projectile averaged over one
  sample interval, from the momentum balance m dv_y/dt = R - m g:
  R / (m g) = 1 + (v_y[i+1] - v_y[i]) / (g (t[i+1] - t[i])) (exact for the interval's
  impulse, unlike the instantaneous contact force fy of one sample);
- depth d = surface_y - (y - r), the disk's lowest point below the bed's free surface;
- E_in, the part of E_bed carried by the grains whose centre lies below the free surface
  level surface_y (the bed proper, without the ejecta in flight and the rim), from the
  grain states exported to <run>/grains/*.csv (1/2 m v^2 + 1/2 I omega^2 per grain, its m
  and I from its radius, the bed density and the thickness);
- t_1%: the time after which E_bed (or E_in) stays below 1 % of the projectile's initial
  kinetic energy K_0 = 1/2 m v_0^2 (first: the first time it falls below);
- the slow phase runs from 5 ms after impact to the run's end; its mean resistance is
  1 + (v_y(end) - v_y(5 ms)) / (g Delta t);
- the late fraction (d_end - d(t_1%)) / d_end: the share of the final depth gained after
  the bed has come to rest in this sense;
- the friction share: the part of the energy dissipated in the slow phase that tangential
  friction takes (dissipated_friction / (dissipated_normal + dissipated_friction), the
  increments of energy.csv's columns from 5 ms after impact to the end).

    /usr/bin/python3 scripts/slow_phase.py [runs/slow_phase] [--out media/reproduction/slow_phase.png]
"""
import argparse
import json
import math
import os
import re

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TABLE_TIMES_MS = (2, 5, 10, 20)
SLOW_PHASE_START_S = 5e-3      # s after impact
QUIET_FRACTION = 0.01          # of K_0
FORCE_SMOOTHING = 21           # samples of the running mean drawn (1.05 ms at 50 us)
COLOURS = {0.1: "tab:red", 0.5: "tab:blue", 0.9: "tab:green"}


def read_csv(path):
    return np.genfromtxt(path, delimiter=",", names=True)


def read_scene_values(path):
    """The flat 'section.key' -> value of a run's scene.yaml (the block style crater writes:
    top-level keys, and one indented level below them); values as floats or lists of floats."""
    values, section = {}, ""
    for line in open(path):
        line = line.split("#", 1)[0].rstrip()
        match = re.match(r"^( *)([A-Za-z_]+):\s*(.*)$", line)
        if not match:
            continue
        indent, key, text = match.groups()
        if not indent:
            section = key
        elif len(indent) > 2:
            continue          # deeper maps (output.checkpoint...) are not needed here
        name = f"{section}.{key}" if indent else key
        try:
            values[name] = ([float(x) for x in text.strip("[]").split(",")] if text.startswith("[")
                            else float(text))
        except ValueError:
            pass
    return values


def load_run(folder):
    """One run's time series and constants, keyed as the table and figure use them."""
    s = read_scene_values(os.path.join(folder, "scene.yaml"))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    traj = read_csv(os.path.join(folder, "trajectory.csv"))
    energy = read_csv(os.path.join(folder, "energy.csv"))
    r = s["projectile.diameter"] / 2
    m = s["projectile.density"] * math.pi * r * r * s["thickness"]
    inertia = 0.5 * m * r * r
    g = -s["gravity"][1]
    v0 = math.hypot(*s["projectile.velocity"])
    p = summary["projectile"]

    t = traj["t"]
    k_proj = 0.5 * m * (traj["vx"] ** 2 + traj["vy"] ** 2) + 0.5 * inertia * traj["omega"] ** 2
    k_all = np.interp(t, energy["t"], energy["kinetic"] + energy["rotational"])
    t_mid = 0.5 * (t[1:] + t[:-1])
    resistance = 1 + np.diff(traj["vy"]) / (g * np.diff(t))
    return {
        "D": s["projectile.diameter"], "seed": s["bed.seed"], "v0": v0, "e": s["contact.restitution"], "m": m, "g": g, "k0": 0.5 * m * v0 * v0,
        "t_impact": p["impact_time"] or 0.0, "t": t, "vy": traj["vy"],
        "depth": p["surface_y"] - (traj["y"] - r), "e_bed": np.maximum(k_all - k_proj, 0.0),
        "t_mid": t_mid, "resistance": resistance, "wall_s": summary["wall_time_s"],
        "stop": p["stop_criterion"] if p["stopped"] else "cap",
        "diss_n": np.interp(t, energy["t"], energy["dissipated_normal"]),
        "diss_f": np.interp(t, energy["t"], energy["dissipated_friction"]),
        **in_bed_energy(folder, s, p["surface_y"]),
    }


def in_bed_energy(folder, s, surface_y):
    """{"t_in": times [s], "e_in": kinetic energy [J] of the grains below surface_y} from the
    grain states exported to grains/NNNNN.csv (NNNNN: the stored state's index, at
    NNNNN * output.interval); empty arrays where none were exported."""
    grains = os.path.join(folder, "grains")
    names = sorted(os.listdir(grains)) if os.path.isdir(grains) else []
    times, energies = [], []
    for name in names:
        path = os.path.join(grains, name)
        times.append(int(os.path.splitext(name)[0]) * s["output.interval"])   # state index
        g = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None)
        m = s["bed.density"] * math.pi * g["radius"] ** 2 * s["thickness"]
        k = 0.5 * m * (g["vx"] ** 2 + g["vy"] ** 2) + 0.25 * m * g["radius"] ** 2 * g["omega"] ** 2
        energies.append(k[g["y"] < surface_y].sum())
    return {"t_in": np.array(times), "e_in": np.array(energies)}


def quiet_times(run, t_key="t", e_key="e_bed"):
    """(first time the energy series < 1 % K_0, time after which it stays below) [s]."""
    t, quiet = run[t_key], run[e_key] < QUIET_FRACTION * run["k0"]
    if not len(t):
        return math.nan, math.nan
    after = t > run["t_impact"]
    first = t[after & quiet]
    loud = np.flatnonzero(after & ~quiet)
    if not len(loud):
        stays = first[0] if len(first) else math.nan
    else:
        stays = t[loud[-1] + 1] if loud[-1] + 1 < len(t) else math.nan
    return (first[0] if len(first) else math.nan), stays


def table_row(run):
    t, depth = run["t"], run["depth"]
    at = [np.interp(run["t_impact"] + ms * 1e-3, t, depth) * 1e3 if run["t_impact"] + ms * 1e-3 <= t[-1]
          else math.nan for ms in TABLE_TIMES_MS]
    first, stays = quiet_times(run)
    first_in, stays_in = quiet_times(run, "t_in", "e_in")
    t5 = run["t_impact"] + SLOW_PHASE_START_S
    vy5 = np.interp(t5, t, run["vy"])
    slow_r = 1 + (run["vy"][-1] - vy5) / (run["g"] * (t[-1] - t5))
    d_end = depth[-1]
    def late(t_quiet):
        return ((d_end - np.interp(t_quiet, t, depth)) / d_end
                if d_end > 0 and not math.isnan(t_quiet) else math.nan)
    ms = [(x - run["t_impact"]) * 1e3 for x in (first, stays, first_in, stays_in)]
    d_n = run["diss_n"][-1] - np.interp(t5, t, run["diss_n"])
    d_f = run["diss_f"][-1] - np.interp(t5, t, run["diss_f"])
    return at + [d_end * 1e3, t[-1] * 1e3] + ms + [slow_r, late(stays), late(stays_in),
                                                   d_f / (d_n + d_f)]


def fmt(x, digits):
    return "never" if math.isnan(x) else f"{x:.{digits}f}"


def print_table(runs):
    head = (["v [m/s]", "e"] + [f"d({ms} ms)" for ms in TABLE_TIMES_MS]
            + ["d end", "t end [ms]", "end by", "t_1% all: first, stays [ms]",
               "t_1% in bed: first, stays [ms]", "slow R [m g]", "late share: all, in bed",
               "friction share", "wall [s]"])
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for run in runs:
        row = table_row(run)
        cells = [f"{run['v0']:g}", f"{run['e']:g}"] + [f"{x:.2f}" for x in row[:5]]
        cells += [f"{row[5]:.1f}", run["stop"], f"{fmt(row[6], 1)}, {fmt(row[7], 1)}",
                  f"{fmt(row[8], 1)}, {fmt(row[9], 1)}", f"{row[10]:.2f}",
                  f"{fmt(row[11], 2)}, {fmt(row[12], 2)}", f"{row[13]:.2f}", f"{run['wall_s']:.0f}"]
        print("| " + " | ".join(cells) + " |")
    print("(depths d in mm, times after impact except t end; d end <= 0: the disk is at or above the "
          "surface; never: not below 1 % to the run's end)")


def smooth(x, n):
    """Running mean over n samples (n odd), for the force curves' readability."""
    return np.convolve(x, np.ones(n) / n, mode="same") if n > 1 else x


def draw(runs, out):
    speeds = sorted({r["v0"] for r in runs})
    fig, axes = plt.subplots(3, len(speeds), figsize=(5.5 * len(speeds), 10), sharex="col", squeeze=False)
    for col, v in enumerate(speeds):
        ke_ax, f_ax, d_ax = axes[:, col]
        for run in sorted((r for r in runs if r["v0"] == v), key=lambda r: r["e"]):
            c, lab = COLOURS.get(run["e"], "k"), f"e = {run['e']:g}"
            t_ms = (run["t"] - run["t_impact"]) * 1e3
            ke_ax.semilogy(t_ms, np.maximum(run["e_bed"], 1e-12), color=c, lw=1)
            if len(run["t_in"]):
                ke_ax.semilogy((run["t_in"] - run["t_impact"]) * 1e3, np.maximum(run["e_in"], 1e-12),
                               color=c, ls="--", marker=".", ms=3, lw=1)
            f_ax.plot((run["t_mid"] - run["t_impact"]) * 1e3, smooth(run["resistance"], FORCE_SMOOTHING), color=c, lw=1)
            d_ax.plot(t_ms, run["depth"] * 1e3, color=c, lw=1.2, label=lab)
            _, stays = quiet_times(run, "t_in", "e_in")
            if not math.isnan(stays):
                d_ax.axvline((stays - run["t_impact"]) * 1e3, color=c, ls=":", lw=1)
        first = runs[[r["v0"] for r in runs].index(v)]
        k0 = first["k0"]
        ke_ax.axhline(QUIET_FRACTION * k0, color="grey", ls="--", lw=1, label="1 % of K$_0$")
        ke_ax.set_title(f"{first['D'] * 1e3:g} mm glass disk at {v:g} m/s (K$_0$ = {k0 * 1e3:.3g} mJ)")
        ke_ax.set_ylabel("bed kinetic energy [J]")
        ke_ax.set_ylim(1e-4 * k0, 2 * k0)
        f_ax.set_yscale("symlog", linthresh=1, linscale=0.5)
        f_ax.set_ylim(-10, None)
        f_ax.axhline(1, color="grey", ls="--", lw=0.8)
        f_ax.set_ylabel(f"resistance R / (m g), {FORCE_SMOOTHING}-sample mean")
        d_ax.axhline(0, color="grey", lw=0.8)
        d_ax.set_ylabel("depth [mm] (dotted: E$_{in}$ < 1 % K$_0$ from here)")
        d_ax.set_xlabel("time after impact [ms]")
        for ax in (ke_ax, f_ax, d_ax):
            ax.grid(alpha=0.3)
        ke_ax.plot([], [], color="k", lw=1, label="all grains (energy.csv)")
        ke_ax.plot([], [], color="k", ls="--", marker=".", lw=1, label="grains below the surface")
        ke_ax.legend(fontsize=8, loc="upper right")
        d_ax.legend(fontsize=8, loc="lower right")
    fig.suptitle(f"The slow phase: primary bed (w = 10 %), seed {runs[0]['seed']:g}, k$_n$ = 4e6 N/m, dt = t$_c$/50")
    fig.tight_layout()
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    fig.savefig(out, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="?", default="runs/slow_phase")
    ap.add_argument("--out", default="media/reproduction/slow_phase.png")
    args = ap.parse_args()
    names = sorted(n for n in os.listdir(args.runs) if re.fullmatch(r"v[\d.]+_e[\d.]+", n)
                   and os.path.exists(os.path.join(args.runs, n, "summary.json")))
    runs = sorted((load_run(os.path.join(args.runs, n)) for n in names), key=lambda r: (r["v0"], r["e"] != 0.5, r["e"]))
    print_table(runs)
    draw(runs, args.out)
    print(f"figure: {args.out}")


if __name__ == "__main__":
    main()
