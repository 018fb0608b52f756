#!/usr/bin/env python3
"""A LAMMPS data file (atom_style sphere, 2D) from a Crater run's final_state.csv.

    make_data.py RUN_DIR/final_state.csv OUT [--density 2500 --projectile-density 7800
                                               --thickness 1.5e-3 --width 0.24 --height 0.5]

Run `crater run scenes/bench/reference.yaml --set time.end=0` first: its final_state.csv
is the prepared bed with the projectile placed above it, at t = 0.
"""
import argparse
import csv


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("state")
    parser.add_argument("out")
    parser.add_argument("--density", type=float, default=2500.0)
    parser.add_argument("--projectile-density", type=float, default=7800.0)
    parser.add_argument("--thickness", type=float, default=1.5e-3)
    parser.add_argument("--width", type=float, default=0.24)
    parser.add_argument("--height", type=float, default=0.5)
    args = parser.parse_args()
    with open(args.state, newline="") as f:
        bodies = list(csv.DictReader(f))
    lines = [
        "Crater reference bed (from %s)" % args.state,
        "",
        "%d atoms" % len(bodies),
        "2 atom types",
        "",
        "0 %.17g xlo xhi" % args.width,
        "0 %.17g ylo yhi" % args.height,
        "-5e-4 5e-4 zlo zhi",
        "",
        "Atoms # sphere",
        "",
    ]
    for n, b in enumerate(bodies, start=1):
        projectile = b["kind"] == "projectile"
        rho = args.projectile_density if projectile else args.density
        # LAMMPS (Debian's 2021 build) makes a sphere's mass 4/3 pi r^3 rho' also in 2D;
        # rho' = 3 rho t / (4 r) gives Crater's disk mass rho pi r^2 t. The deck prints the
        # mass it got, and compare_lammps.sh checks it.
        r = float(b["radius"])
        lines.append("%d %d %.17g %.17g %.17g %.17g 0" % (
            n, 2 if projectile else 1, 2 * r, 3.0 * rho * args.thickness / (4.0 * r),
            float(b["x"]), float(b["y"])))
    lines += ["", "Velocities", ""]
    for n, b in enumerate(bodies, start=1):
        lines.append("%d %.17g %.17g 0 0 0 %.17g" % (n, float(b["vx"]), float(b["vy"]), float(b["omega"])))
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
