"""The spin kind of plot_sweep.py, the seed's figures 3-4: trajectories under the surface,
the final x offset against omega, spins -w and +w paired on the same bed, and the friction
mechanism (the spin lost against the lateral velocity gained).
"""
import math
import os

import numpy as np

from sweep_stats import line_fit, mean_se
from sweep_table import (axis_label, ensemble_stats, groups_of, number, plt, projectile_radius,
                         read_trajectory, save)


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
          "| bed | ω [rad/s] | n | final x offset [mm] | t | max depth [mm] | final depth [mm] | "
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
