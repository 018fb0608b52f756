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
import json
import math
import os
import sys

import numpy as np

from spin_plots import plot_spin
from sweep_stats import (compare_models, line_fit, mean_se, paired_relative_difference,
                         poncelet_fit, power_fit)
from sweep_table import (axis_label, ensemble_stats, groups_of, label_of, number, plt,
                         read_table, read_trajectory, save, sort_key, swept_columns)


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
        ax_log.set_title("(b) log-log, power-law fits (95 % CI)")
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
          "interval lies within ±5 %. Pairs for ±5 %: how many pairs would pass if more kept this "
          "mean and spread (none: the mean itself is 5 % or more).", "",
          f"| {args.group or 'group'} | {args.x} | quantity | n | mean [%] | 95 % interval [%] | pass "
          "| pairs for ±5 % |",
          "|---|---|---|---|---|---|---|---|"]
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
                needed = p["pairs_needed"] if p["pairs_needed"] is not None else "none"
                md.append(f"| {g if g is not None else 'all'} | {other} | {name} | {p['n']} | "
                          f"{p['mean'] * 100:.2f} | {interval} | {verdict} | {needed if p['n'] > 1 else '–'} |")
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
