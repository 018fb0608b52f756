"""A crater sweep's table and run folders, and the figure helpers the plot kinds share.

sweep.csv has one row per run: the run's name, the swept columns, its status and its
summary; each run's folder holds trajectory.csv and scene.yaml. Used by plot_sweep.py and
spin_plots.py.
"""
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sweep_stats import mean_se  # noqa: E402

DPI = 110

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
