#!/usr/bin/python3
"""Two sweeps of the same study on different set-ups (a larger bed, another bed type), run
by run unpaired: per group (a diameter) and x (a speed), each sweep's mean ± standard error
of a quantity over its ensemble (the bed seeds), the difference with its 95 % Welch interval
(sweep_stats.welch_difference), and, for a penetration sweep, how many runs end buried
(final depth > D/2) in each. Prints markdown tables.

    /usr/bin/python3 scripts/compare_sweeps.py REFERENCE.csv OTHER.csv \\
        [--x speed] [--group diameter] [--quantity max_depth] [--scale 1000] [--unit mm]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_stats as st  # noqa: E402
from sweep_table import number, read_table, sort_key  # noqa: E402


def values(rows, group_col, group, x_col, x, quantity):
    return [number(r[quantity]) for r in rows if r[group_col] == group and r[x_col] == x]


def buried_count(rows, group_col, group, x_col=None, x=None):
    """Runs of the group (at x, if given) whose final depth exceeds half the diameter."""
    if group_col != "diameter" or not rows or "final_depth" not in rows[0]:
        return None
    picked = [r for r in rows if r[group_col] == group and (x_col is None or r[x_col] == x)]
    return sum(number(r["final_depth"]) > 0.5 * number(group) for r in picked), len(picked)


def group_table(reference, other, args, group):
    xs = sorted({r[args.x] for r in reference if r[args.group] == group} &
                {r[args.x] for r in other if r[args.group] == group}, key=sort_key)
    with_buried = buried_count(reference, args.group, group) is not None
    lines = [f"| {args.x} | reference [{args.unit}] | other [{args.unit}] | other − reference [95 %] | relative |"
             + (" buried ref, other |" if with_buried else ""),
             "|---|---|---|---|---|" + ("---|" if with_buried else "")]
    relatives, apart = [], 0
    for x in xs:
        a = values(reference, args.group, group, args.x, x, args.quantity)
        b = values(other, args.group, group, args.x, x, args.quantity)
        ma, sa, _ = st.mean_se(a)
        mb, sb, _ = st.mean_se(b)
        d = st.welch_difference(a, b)
        relatives.append(d["relative"])
        apart += d["ci"] < abs(d["difference"])
        k = args.scale
        row = (f"| {x} | {k * ma:.3g} ± {k * sa:.2g} | {k * mb:.3g} ± {k * sb:.2g} | "
               f"{k * d['difference']:+.3g} ± {k * d['ci']:.2g} | {100 * d['relative']:+.0f} % |")
        if with_buried:
            counts = buried_count(reference, args.group, group, args.x, x)
            other_counts = buried_count(other, args.group, group, args.x, x)
            row += f" {counts[0]}/{counts[1]}, {other_counts[0]}/{other_counts[1]} |"
        lines.append(row)
    finite = [r for r in relatives if r == r]
    summary = (f"{len(xs)} values of {args.x}; the interval excludes 0 at {apart}; relative difference "
               f"{100 * min(finite):+.0f} to {100 * max(finite):+.0f} %, mean {100 * sum(finite) / len(finite):+.1f} %"
               if finite else f"{len(xs)} values of {args.x}")
    return lines, summary


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("reference")
    parser.add_argument("other")
    parser.add_argument("--x", default="speed")
    parser.add_argument("--group", default="diameter")
    parser.add_argument("--quantity", default="max_depth")
    parser.add_argument("--scale", type=float, default=1000.0, help="multiplies the quantity (m to mm)")
    parser.add_argument("--unit", default="mm")
    args = parser.parse_args(argv)
    reference, other = read_table(args.reference), read_table(args.other)
    for name, rows in (("reference", reference), ("other", other)):
        for column in (args.x, args.group, args.quantity):
            if not rows or column not in rows[0]:
                parser.error(f"{name} table {getattr(args, name)} has no column '{column}'")
    groups = sorted({r[args.group] for r in reference} & {r[args.group] for r in other}, key=sort_key)
    for group in groups:
        lines, summary = group_table(reference, other, args, group)
        print(f"\n{args.group} = {group}: {summary}\n")
        print("\n".join(lines))
        totals = buried_count(reference, args.group, group), buried_count(other, args.group, group)
        if totals[0]:
            print(f"\nburied: {totals[0][0]} of {totals[0][1]} (reference), {totals[1][0]} of {totals[1][1]} (other)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
