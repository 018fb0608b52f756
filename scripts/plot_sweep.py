#!/usr/bin/env python3
"""Figures and fits of a crater sweep (called by `crater sweep`, or by hand).

    plot_sweep.py --table OUT/sweep.csv --runs OUT/runs --out OUT/plots --kind KIND
                  [--x COL] [--group COL] [--ensemble COL] [--quiet]

KIND generic: max and final depth against --x, one curve per --group value.
KIND penetration: the seed's figure 2: depth against impact speed with linear fits, log-log
  with power-law fits (exponent and its 95 % interval), the time to reach the deepest point,
  and the competing laws (linear with offset, power law, Poncelet log) compared by AICc
  with Akaike weights and a stated significance (scripts/sweep_stats.py).
KIND spin: the seed's figures 3-4: trajectories under the surface, final x offset against
  omega, and the friction mechanism (spin lost against lateral velocity gained).
KIND convergence: each set-up (the values of --x) against the first one, per --group value,
  paired by --ensemble (the same bed seed): the mean paired relative difference of the
  depths and the x offset with its 95 % interval, and whether it lies within +-5 %. Where
  the --group values come in pairs -w, +w (a spin sweep's omega), also the drift
  final_x_offset(-w) - final_x_offset(+w) of each seed, paired the same way.

Every point is an ensemble over --ensemble (default: the column "seed" if there is one):
mean and standard error (sample standard deviation / sqrt(n)). Depths are plotted in mm.
Also writes OUT/plots/analysis.md (Markdown tables) and OUT/plots/fits.json.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sweep_stats import (compare_models, line_fit, mean_se, paired_relative_difference,  # noqa: E402
                         poncelet_fit, power_fit)

DPI = 110


# ---------------------------------------------------------------- table reading
def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return float("nan")


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_sweep: {path} has no runs")
    return rows


def swept_columns(rows):
    header = list(rows[0].keys())
    return header[1:header.index("status")]


def sort_key(text):
    value = number(text)
    return (0, value, "") if math.isfinite(value) else (1, 0.0, text)


def groups_of(rows, column):
    if not column:
        return [None]
    return sorted({r[column] for r in rows}, key=sort_key)


def ensemble_stats(rows, x_col, group_col, quantity):
    """{group: (xs, means, ses, ns)} over the ensemble of each (group, x)."""
    out = {}
    for g in groups_of(rows, group_col):
        sub = [r for r in rows if group_col is None or r[group_col] == g]
        xs = sorted({r[x_col] for r in sub}, key=sort_key)
        stats = [mean_se([number(r[quantity]) for r in sub if r[x_col] == x]) for x in xs]
        out[g] = ([number(x) for x in xs], [s[0] for s in stats], [s[1] for s in stats], [s[2] for s in stats])
    return out


def read_trajectory(runs_dir, run):
    path = os.path.join(runs_dir, run, "trajectory.csv")
    if not os.path.exists(path):
        return None
    data = np.genfromtxt(path, delimiter=",", names=True)
    return data if data.size > 1 else None


def projectile_radius(runs_dir, run):
    """projectile.diameter / 2 from the run's scene.yaml (written by crater; no YAML library)."""
    with open(os.path.join(runs_dir, run, "scene.yaml")) as f:
        text = f.read()
    m = re.search(r"^projectile:\s*\n(?:[ \t]+.*\n)*?[ \t]+diameter:\s*([0-9.eE+-]+)", text, re.M)
    return 0.5 * float(m.group(1)) if m else float("nan")


def label_of(column, value):
    names = {"diameter": ("D", 1e3, "mm"), "projectile.diameter": ("D", 1e3, "mm"),
             "omega": ("ω", 1, "rad/s"), "projectile.omega": ("ω", 1, "rad/s")}
    if column in names and math.isfinite(number(value)):
        sym, scale, unit = names[column]
        return f"{sym} = {number(value) * scale:g} {unit}"
    return f"{column} = {value}"


def axis_label(column):
    known = {"speed": "impact speed v [m/s]", "omega": "projectile spin ω [rad/s]",
             "projectile.omega": "projectile spin ω [rad/s]", "diameter": "projectile diameter [m]",
             "projectile.diameter": "projectile diameter [m]"}
    return known.get(column, column)


def save(fig, path, quiet):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    if not quiet:
        print(f"plot_sweep: wrote {path}")


# ---------------------------------------------------------------- kinds
def plot_generic(rows, args):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, quantity, title in zip(axes, ["max_depth", "final_depth"], ["maximum depth", "final depth"]):
        for g, (xs, means, ses, _) in ensemble_stats(rows, args.x, args.group, quantity).items():
            ax.errorbar(xs, np.array(means) * 1e3, yerr=np.array(ses) * 1e3, marker="o", capsize=3,
                        label=label_of(args.group, g) if g is not None else None)
        ax.set_xlabel(axis_label(args.x))
        ax.set_ylabel(f"{title} [mm]")
        ax.set_title(f"{title} (mean ± s.e. over {args.ensemble or 'runs'})")
        if args.group:
            ax.legend()
    save(fig, os.path.join(args.out, "depth.png"), args.quiet)
    return {}, ""


def time_to_max_depth(runs_dir, rows):
    """t(deepest point) - t(first contact), from each run's trajectory, added to each row."""
    for r in rows:
        traj = read_trajectory(runs_dir, r["run"])
        t_imp = number(r.get("impact_time"))
        if traj is None or not math.isfinite(t_imp):
            r["t_max_depth"] = "nan"
            continue
        r["t_max_depth"] = str(float(traj["t"][np.argmin(traj["y"])]) - t_imp)


def plot_penetration(rows, args):
    time_to_max_depth(args.runs, rows)
    fits = {}
    md = ["## Fits of depth against impact speed", "",
          "Linear fits d = a + b v, power laws d = A v^n and Poncelet d = A ln(1 + B v²), each by "
          "least squares in d on every run (not on the means); 95 % intervals from Student's t "
          "(first order for the two nonlinear laws); rms = root-mean-square residual of the runs. "
          "The laws are compared by AICc (n ln(RSS/n) + 2k + 2k(k+1)/(n-k-1), k = 3): the best is "
          "significant only when every other law lies more than ΔAICc = 2 above it; w = Akaike "
          "weights.", ""]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for quantity, title in [("max_depth", "maximum depth"), ("final_depth", "final depth")]:
        fig, (ax_lin, ax_log) = plt.subplots(1, 2, figsize=(11, 4.3))
        md += [f"### {title}", "",
               "| group | linear: slope [mm/(m/s)] | intercept [mm] | R² | rms [mm] | "
               "power law n (all v) | n (v ≤ 20 m/s) | n (v ≥ 30 m/s) | power rms [mm] | "
               "Poncelet A [mm] | B [s²/m²] | Poncelet rms [mm] | w linear, power, Poncelet | verdict |",
               "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for k, g in enumerate(groups_of(rows, args.group)):
            sub = [r for r in rows if args.group is None or r[args.group] == g]
            v = np.array([number(r[args.x]) for r in sub])
            d = np.array([number(r[quantity]) for r in sub])
            keep = np.isfinite(v) & np.isfinite(d)
            v, d = v[keep], d[keep]
            c = colours[k % len(colours)]
            xs, means, ses, _ = ensemble_stats(sub, args.x, None, quantity)[None]
            name = label_of(args.group, g) if g is not None else "all"
            lin = line_fit(v, d)
            pw = power_fit(v, d)
            low = power_fit(v[v <= 20], d[v <= 20])
            high = power_fit(v[v >= 30], d[v >= 30])
            pon = poncelet_fit(v, d)
            comparison = compare_models({"linear": lin, "power": pw, "poncelet": pon})
            fits.setdefault(quantity, {})[str(g)] = {"linear": lin, "power": pw, "power_low": low,
                                                     "power_high": high, "poncelet": pon,
                                                     "comparison": comparison}
            ax_lin.errorbar(xs, np.array(means) * 1e3, yerr=np.array(ses) * 1e3, fmt="o", color=c,
                            capsize=3, label=name)
            vv = np.linspace(0, max(xs) * 1.02, 100)
            if lin:
                ax_lin.plot(vv, (lin["intercept"] + lin["slope"] * vv) * 1e3, "-", color=c, lw=1,
                            label=f"linear fit, slope {lin['slope'] * 1e3:.3g} mm/(m/s)")
            ax_lin.plot(vv, pon["A"] * np.log1p(pon["B"] * vv ** 2) * 1e3, ":", color=c, lw=1)
            ax_log.errorbar(xs, np.array(means) * 1e3, yerr=np.array(ses) * 1e3, fmt="o", color=c,
                            capsize=3, label=name)
            if pw:
                vl = np.linspace(min(xs), max(xs), 50)
                ax_log.plot(vl, pw["prefactor"] * vl ** pw["exponent"] * 1e3, "-", color=c, lw=1,
                            label=f"v^n, n = {pw['exponent']:.2f} ± {pw['exponent_ci']:.2f}")

            def weights(c):
                return ", ".join(f"{c['weights'][k]:.2f}" for k in ("linear", "power", "poncelet")) if c else "–"

            def fmt_n(f):
                return f"{f['exponent']:.3f} ± {f['exponent_ci']:.3f}" if f else "–"
            md.append(f"| {name} | {lin['slope'] * 1e3:.4f} ± {lin['slope_ci'] * 1e3:.4f} | "
                      f"{lin['intercept'] * 1e3:.2f} ± {lin['intercept_ci'] * 1e3:.2f} | {lin['r2']:.4f} | "
                      f"{lin['rms'] * 1e3:.3f} | {fmt_n(pw)} | {fmt_n(low)} | {fmt_n(high)} | "
                      f"{pw['rms'] * 1e3:.3f} | {pon['A'] * 1e3:.3g} ± {pon['A_ci'] * 1e3:.2g} | "
                      f"{pon['B']:.3g} ± {pon['B_ci']:.2g} | {pon['rms'] * 1e3:.3f} | {weights(comparison)} | "
                      f"{comparison['verdict'] if comparison else '–'} |")
        md.append("")
        ax_lin.plot([], [], "k:", lw=1, label="Poncelet fit A ln(1 + B v²)")
        ax_lin.set_xlim(left=0)
        ax_lin.set_ylim(bottom=0)
        ax_lin.set_xlabel(axis_label(args.x))
        ax_lin.set_ylabel(f"{title} [mm]")
        ax_lin.set_title(f"(a) {title} against impact speed")
        ax_lin.legend(fontsize=7)
        ax_log.set_xscale("log")
        ax_log.set_yscale("log")
        vref = np.array([5.0, 65.0])
        y0 = np.nanmax([np.nanmean(ensemble_stats(rows, args.x, None, quantity)[None][1][:1])]) * 1e3
        ax_log.plot(vref, y0 * (vref / 5) ** 0.5, "k--", lw=0.8, label="slope 1/2 (seed)")
        ax_log.plot(vref, y0 * (vref / 5) ** 1.0, "k-.", lw=0.8, label="slope 1 (Ciamarra 2004)")
        ax_log.set_xlabel(axis_label(args.x))
        ax_log.set_ylabel(f"{title} [mm]")
        ax_log.set_title(f"(b) log-log, power-law fits (95 % CI)")
        ax_log.legend(fontsize=7)
        save(fig, os.path.join(args.out, f"penetration_{quantity}.png"), args.quiet)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    md += ["## Time from first contact to the deepest point", "",
           "| group | " + " | ".join(f"v = {x:g}" for x in ensemble_stats(rows, args.x, None, "t_max_depth")[None][0]) + " |",
           "|---|" + "---|" * len(ensemble_stats(rows, args.x, None, "t_max_depth")[None][0])]
    for k, (g, (xs, means, ses, _)) in enumerate(ensemble_stats(rows, args.x, args.group, "t_max_depth").items()):
        ax.errorbar(xs, np.array(means) * 1e3, yerr=np.array(ses) * 1e3, marker="o", capsize=3,
                    label=label_of(args.group, g) if g is not None else None)
        md.append(f"| {label_of(args.group, g) if g is not None else 'all'} | " +
                  " | ".join(f"{m * 1e3:.2f} ± {s * 1e3:.2f}" for m, s in zip(means, ses)) + " |")
    md += ["", "(times in ms)", ""]
    ax.set_xlabel(axis_label(args.x))
    ax.set_ylabel("time to the deepest point [ms]")
    ax.set_title("(c) stopping time (Ciamarra 2004: independent of v)")
    ax.set_ylim(bottom=0)
    if args.group:
        ax.legend()
    save(fig, os.path.join(args.out, "penetration_stop_time.png"), args.quiet)

    md += ["## Ensemble means", "", f"| group | {args.x} | n | max depth [mm] | final depth [mm] |",
           "|---|---|---|---|---|"]
    for g in groups_of(rows, args.group):
        sub = [r for r in rows if args.group is None or r[args.group] == g]
        for x in sorted({r[args.x] for r in sub}, key=sort_key):
            m1, s1, n = mean_se([number(r["max_depth"]) for r in sub if r[args.x] == x])
            m2, s2, _ = mean_se([number(r["final_depth"]) for r in sub if r[args.x] == x])
            md.append(f"| {label_of(args.group, g) if g is not None else 'all'} | {x} | {n} | "
                      f"{m1 * 1e3:.2f} ± {s1 * 1e3:.2f} | {m2 * 1e3:.2f} ± {s2 * 1e3:.2f} |")
    return fits, "\n".join(md) + "\n"


def spin_mechanism(runs_dir, r):
    """From one trajectory: the lateral velocity gained and the spin lost over the spin-down
    (first contact to the time |omega| has fallen to half its impact value, or the deepest point).
    For friction at the bottom contact only, I dw = R m dvx with I = m R^2 / 2, so the index
    R (w_s - w0) / (2 vx_s) is 1; side contacts change the spin without pushing sideways."""
    traj = read_trajectory(runs_dir, r["run"])
    t_imp = number(r.get("impact_time"))
    if traj is None or not math.isfinite(t_imp):
        return None
    R = projectile_radius(runs_dir, r["run"])
    after = traj["t"] >= t_imp
    t, w, vx, y = traj["t"][after], traj["omega"][after], traj["vx"][after], traj["y"][after]
    if len(t) < 3:
        return None
    w0 = w[0]
    k_deep = int(np.argmin(y))
    k = k_deep
    if abs(w0) > 0:
        half = np.nonzero(np.abs(w) <= 0.5 * abs(w0))[0]
        if len(half):
            k = min(int(half[0]), k_deep) if half[0] > 0 else k_deep
    return {"t_spin": float(t[k] - t[0]), "vx_s": float(vx[k]), "dw": float(w[k] - w0), "R": R,
            "index": float(R * (w[k] - w0) / (2 * vx[k])) if abs(vx[k]) > 1e-9 else float("nan"),
            "max_vx": float(vx[np.argmax(np.abs(vx[:k_deep + 1]))])}


def paired_spin_table(rows, args, beds, omegas):
    """Spin +w against -w on the same bed (same seed): the bed's own bias (a crystal plane
    that pushes every projectile one way) cancels in the difference."""
    md = ["## Paired by bed: spin -ω against +ω on the same seed", "",
          "Per seed: Δx = offset(−ω) − offset(+ω) (the seed's claim: > 0); the lateral speed "
          "difference Δvx_s = vx_s(−ω) − vx_s(+ω); the spin-loss difference R (Δω(−ω) − Δω(+ω)) / 2, "
          "which equals Δvx_s when all the spin is lost by friction at the bottom contact "
          "(ratio 1); and the slope of offset against ω fitted per seed. Mean ± s.e. over seeds.", "",
          "| bed | ω | n | Δx [mm] | t | Δvx_s [m/s] | R ΔΔω / 2 [m/s] | ratio |",
          "|---|---|---|---|---|---|---|---|"]
    seeds = groups_of(rows, args.ensemble) if args.ensemble else [None]
    for bed in beds:
        sub = [r for r in rows if args.group is None or r[args.group] == bed]
        by = {(r[args.x], r.get(args.ensemble)): r for r in sub}
        for w in omegas:
            if number(w) <= 0 or (str(-int(number(w))) not in {x for x in omegas}):
                continue
            wn = str(-int(number(w)))
            dx, dv, dl = [], [], []
            for seed in seeds:
                a, b = by.get((wn, seed)), by.get((w, seed))
                if not a or not b:
                    continue
                dx.append(number(a["final_x_offset"]) - number(b["final_x_offset"]))
                ma, mb = spin_mechanism(args.runs, a), spin_mechanism(args.runs, b)
                if ma and mb:
                    dv.append(ma["vx_s"] - mb["vx_s"])
                    dl.append(ma["R"] * (ma["dw"] - mb["dw"]) / 2)
            m, se, n = mean_se(dx)
            v, sv, _ = mean_se(dv)
            l, sl, _ = mean_se(dl)
            md.append(f"| {bed} | {w} | {n} | {m * 1e3:.2f} ± {se * 1e3:.2f} | "
                      f"{(m / se if se > 0 else float('nan')):.1f} | {v:.3f} ± {sv:.3f} | {l:.3f} ± {sl:.3f} | "
                      f"{(v / l if l else float('nan')):.2f} |")
        slopes = []
        for seed in seeds:
            pts = [r for r in sub if r.get(args.ensemble) == seed]
            fit = line_fit([number(r[args.x]) for r in pts], [number(r["final_x_offset"]) for r in pts])
            if fit:
                slopes.append(fit["slope"])
        m, se, n = mean_se(slopes)
        md.append(f"| {bed} | slope per seed | {n} | {m * 1e6:.2f} ± {se * 1e6:.2f} µm per rad/s | "
                  f"{(m / se if se > 0 else float('nan')):.1f} | | | |")
    md.append("")
    return md


def plot_spin(rows, args):
    omegas = groups_of(rows, args.x)
    beds = groups_of(rows, args.group)
    cmap = plt.get_cmap("coolwarm")
    wmax = max(abs(number(w)) for w in omegas) or 1.0
    fig, axes = plt.subplots(1, len(beds), figsize=(5.2 * len(beds), 4.6), squeeze=False)
    for ax, bed in zip(axes[0], beds):
        for w in omegas:
            colour = cmap(0.5 + 0.5 * number(w) / wmax)
            first = True
            for r in rows:
                if r[args.x] != w or (args.group and r[args.group] != bed):
                    continue
                traj = read_trajectory(args.runs, r["run"])
                if traj is None:
                    continue
                R = projectile_radius(args.runs, r["run"])
                depth = number(r["surface_y"]) - (traj["y"] - R)
                dx = traj["x"] - number(r["impact_x"])
                below = depth > 0
                ax.plot(dx[below] * 1e3, depth[below] * 1e3, color=colour, lw=1, alpha=0.8,
                        label=f"ω = {number(w):g} rad/s" if first else None)
                first = False
        ax.invert_yaxis()
        ax.axvline(0, color="k", lw=0.5)
        ax.set_xlabel("x offset from the impact point [mm] (+ right)")
        ax.set_ylabel("depth below the surface [mm]")
        ax.set_title(f"trajectories, v = 30 m/s, bed {bed} (one line per seed)" if bed else "trajectories")
        ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, "spin_trajectories.png"), args.quiet)

    fig, ax = plt.subplots(figsize=(6, 4.3))
    md = ["## Final x offset against spin", "",
          "Mean ± standard error over the seeds; t = mean / s.e. (|t| > 2.8 is significant at 95 % "
          "for 5 seeds); x offset positive to the right.", "",
          f"| bed | ω [rad/s] | n | final x offset [mm] | t | max depth [mm] | final depth [mm] | "
          "lateral speed gained vx_s [m/s] | spin lost Δω [rad/s] | bottom-contact index R Δω / (2 vx_s) |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    fits = {}
    for bed in beds:
        sub = [r for r in rows if args.group is None or r[args.group] == bed]
        xs, means, ses, _ = ensemble_stats(sub, args.x, None, "final_x_offset")[None]
        ax.errorbar(xs, np.array(means) * 1e3, yerr=np.array(ses) * 1e3, marker="o", capsize=3,
                    label=f"bed {bed}" if bed else None)
        fit = line_fit([number(r[args.x]) for r in sub], [number(r["final_x_offset"]) for r in sub])
        fits[str(bed)] = {"offset_per_omega": fit}
        for w in omegas:
            runs = [r for r in sub if r[args.x] == w]
            m, s, n = mean_se([number(r["final_x_offset"]) for r in runs])
            m1, s1, _ = mean_se([number(r["max_depth"]) for r in runs])
            m2, s2, _ = mean_se([number(r["final_depth"]) for r in runs])
            mech = [spin_mechanism(args.runs, r) for r in runs]
            mech = [x for x in mech if x]
            vx, svx, _ = mean_se([x["vx_s"] for x in mech])
            dw, sdw, _ = mean_se([x["dw"] for x in mech])
            idx, sidx, _ = mean_se([x["index"] for x in mech])
            tval = m / s if s > 0 else float("nan")
            md.append(f"| {bed} | {w} | {n} | {m * 1e3:.2f} ± {s * 1e3:.2f} | {tval:.1f} | "
                      f"{m1 * 1e3:.2f} ± {s1 * 1e3:.2f} | {m2 * 1e3:.2f} ± {s2 * 1e3:.2f} | "
                      f"{vx:.3f} ± {svx:.3f} | {dw:.0f} ± {sdw:.0f} | "
                      f"{idx:.2f} ± {sidx:.2f} |")
        if fit:
            md.append(f"| {bed} | linear fit | {fit['n']} | slope {fit['slope'] * 1e6:.3f} ± "
                      f"{fit['slope_ci'] * 1e6:.3f} µm per rad/s | | | | | | |")
    md.append("")
    md += paired_spin_table(rows, args, beds, omegas)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel(axis_label(args.x))
    ax.set_ylabel("final x offset [mm] (+ right)")
    ax.set_title("final x offset against spin (mean ± s.e.)")
    ax.legend()
    save(fig, os.path.join(args.out, "spin_x_offset.png"), args.quiet)

    # The mechanism: spin and lateral velocity against time after impact, seed-averaged.
    fig, (ax_w, ax_v) = plt.subplots(1, 2, figsize=(11, 4.2))
    bed0 = beds[0]
    for w in omegas:
        colour = cmap(0.5 + 0.5 * number(w) / wmax)
        curves = []
        for r in rows:
            if r[args.x] != w or (args.group and r[args.group] != bed0):
                continue
            traj = read_trajectory(args.runs, r["run"])
            if traj is None:
                continue
            t = traj["t"] - number(r["impact_time"])
            curves.append((t, traj["omega"], traj["vx"]))
        if not curves:
            continue
        grid = np.linspace(0, min(c[0][-1] for c in curves), 200)
        wm = np.mean([np.interp(grid, c[0], c[1]) for c in curves], axis=0)
        vm = np.mean([np.interp(grid, c[0], c[2]) for c in curves], axis=0)
        ax_w.plot(grid * 1e3, wm, color=colour, label=f"ω0 = {number(w):g} rad/s")
        ax_v.plot(grid * 1e3, vm, color=colour, label=f"ω0 = {number(w):g} rad/s")
    ax_w.set_xlabel("time after first contact [ms]")
    ax_w.set_ylabel("projectile spin ω [rad/s]")
    ax_w.set_title(f"spin, seed mean (bed {bed0})")
    ax_v.set_xlabel("time after first contact [ms]")
    ax_v.set_ylabel("projectile vx [m/s] (+ right)")
    ax_v.set_title(f"lateral velocity, seed mean (bed {bed0})")
    ax_v.axhline(0, color="k", lw=0.5)
    ax_w.legend(fontsize=7)
    save(fig, os.path.join(args.out, "spin_mechanism.png"), args.quiet)
    return fits, "\n".join(md) + "\n"


CONVERGENCE_QUANTITIES = [("max_depth", "max depth"), ("final_depth", "final depth"),
                          ("depth_at_0.005", "depth 5 ms after impact"), ("final_x_offset", "final x offset")]


def convergence_drift(rows, args, reference, others):
    """Per seed, the drift D = final_x_offset(-w) - final_x_offset(+w) of each pair of --group
    values -w, +w (w > 0), in the reference set-up and in each other one, and the paired
    relative difference of D: Markdown rows and {"w": {other: result}}; none without pairs."""
    if args.group is None or not rows or "final_x_offset" not in rows[0]:
        return [], {}
    values = {number(r[args.group]): r[args.group] for r in rows}
    spins = sorted(w for w in values if w > 0 and -w in values)
    by = {(r[args.x], r[args.group], r.get(args.ensemble)): number(r["final_x_offset"]) for r in rows}
    seeds = sorted({r.get(args.ensemble) for r in rows}, key=lambda s: sort_key(s or ""))

    def drift(setup, w, seed):
        neg, pos = (setup, values[-w], seed), (setup, values[w], seed)
        return by[neg] - by[pos] if neg in by and pos in by else None

    md, results = [], {}
    for w in spins:
        for other in others:
            pairs = [(drift(reference, w, s), drift(other, w, s)) for s in seeds]
            pairs = [(a, b) for a, b in pairs if a is not None and b is not None]
            p = paired_relative_difference([a for a, _ in pairs], [b for _, b in pairs])
            p["reference_mm"] = [a * 1e3 for a, _ in pairs]
            p["other_mm"] = [b * 1e3 for _, b in pairs]
            results.setdefault(values[w], {})[other] = p
            interval = f"[{p['low'] * 100:.1f}, {p['high'] * 100:.1f}]" if p["n"] > 1 else "–"
            verdict = ("pass" if p["passes"] else "FAIL") if p["n"] > 1 else "– (fewer than 2 pairs)"
            md.append(f"| ±{values[w]} | {other} | drift x(−w) − x(+w) | {p['n']} | "
                      f"{p['mean'] * 100:.2f} | {interval} | {verdict} |")
    return md, results


def plot_convergence(rows, args):
    """Set-ups against the first value of --x, paired by --ensemble within each --group."""
    setups = list(dict.fromkeys(r[args.x] for r in rows))  # in the sweep file's order
    reference, others = setups[0], setups[1:]
    md = ["## Paired relative differences against the reference set-up", "",
          f"Reference: {args.x} = {reference}. Per {args.ensemble or 'run'}: r = (other − reference) / "
          "reference; mean ± 95 % half-width (Student's t, n − 1 degrees of freedom). Pass: the "
          "interval lies within ±5 %.", "",
          f"| {args.group or 'group'} | {args.x} | quantity | n | mean [%] | 95 % interval [%] | pass |",
          "|---|---|---|---|---|---|---|"]
    results = {}
    fig, ax = plt.subplots(figsize=(max(5.0, 1.4 * len(others) * len(groups_of(rows, args.group))), 4))
    labels, k = [], 0
    for g in groups_of(rows, args.group):
        sub = [r for r in rows if args.group is None or r[args.group] == g]
        by = {(r[args.x], r.get(args.ensemble)): r for r in sub}
        seeds = sorted({r.get(args.ensemble) for r in sub}, key=lambda s: sort_key(s or ""))
        for other in others:
            for j, (quantity, name) in enumerate(CONVERGENCE_QUANTITIES):
                if quantity not in sub[0]:
                    continue
                pairs = [(number(by[(reference, s)][quantity]), number(by[(other, s)][quantity]))
                         for s in seeds if (reference, s) in by and (other, s) in by]
                p = paired_relative_difference([a for a, _ in pairs], [b for _, b in pairs])
                results.setdefault(str(g), {}).setdefault(other, {})[quantity] = p
                interval = (f"[{p['low'] * 100:.1f}, {p['high'] * 100:.1f}]" if p["n"] > 1 else "–")
                verdict = ("pass" if p["passes"] else "FAIL") if p["n"] > 1 else "– (fewer than 2 pairs)"
                md.append(f"| {g if g is not None else 'all'} | {other} | {name} | {p['n']} | "
                          f"{p['mean'] * 100:.2f} | {interval} | {verdict} |")
                if p["n"] > 1 and math.isfinite(p["ci"]):
                    ax.errorbar([k + 0.15 * j], [p["mean"] * 100], yerr=[p["ci"] * 100], fmt="o", capsize=3,
                                color=plt.rcParams["axes.prop_cycle"].by_key()["color"][j],
                                label=name if k == 0 else None)
            labels.append(f"{other}\n{label_of(args.group, g) if g is not None else ''}")
            k += 1
    drift_md, drift = convergence_drift(rows, args, reference, others)
    md += drift_md
    if drift:
        results["drift"] = drift
    ax.axhspan(-5, 5, color="0.9", zorder=0)
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel(f"paired relative difference against {reference} [%]")
    ax.set_title("set-up convergence (95 % intervals; grey: ±5 %)")
    if labels:
        ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, "convergence.png"), args.quiet)
    md.append("")
    return {"reference": reference, "paired": results}, "\n".join(md) + "\n"


def json_safe(value):
    """The fits with NaN and infinities as null, so fits.json is strict JSON."""
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--table", required=True)
    p.add_argument("--runs", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--kind", default="generic", choices=["generic", "penetration", "spin", "convergence"])
    p.add_argument("--x")
    p.add_argument("--group")
    p.add_argument("--ensemble")
    p.add_argument("--quiet", action="store_true")
    args = p.parse_args()
    all_rows = read_table(args.table)
    rows = [r for r in all_rows if r["status"] == "done"]
    if not rows:
        sys.exit("plot_sweep: no run is done yet")
    columns = swept_columns(all_rows)
    if args.ensemble is None and "seed" in columns:
        args.ensemble = "seed"
    others = [c for c in columns if c != args.ensemble]
    args.x = args.x or (others[0] if others else columns[0])
    if args.group is None:
        rest = [c for c in others if c != args.x]
        args.group = rest[0] if rest else None
    os.makedirs(args.out, exist_ok=True)
    kind = {"generic": plot_generic, "penetration": plot_penetration, "spin": plot_spin,
            "convergence": plot_convergence}[args.kind]
    fits, md = kind(rows, args)
    header = (f"# Sweep analysis ({args.kind})\n\n{len(rows)} of {len(all_rows)} runs done; "
              f"x = {args.x}, groups = {args.group}, ensemble = {args.ensemble}.\n\n")
    with open(os.path.join(args.out, "analysis.md"), "w") as f:
        f.write(header + md)
    with open(os.path.join(args.out, "fits.json"), "w") as f:
        json.dump(json_safe(fits), f, indent=2)


if __name__ == "__main__":
    main()
