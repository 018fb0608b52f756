#!/usr/bin/env python3
"""Penetration depth against impact speed: one run a speed through crater.run, the depth
from each run's summary.json, a matplotlib plot of the two.

    PYTHONPATH=build/python /usr/bin/python3 examples/penetration_sweep.py [--tiny] [--out DIR]

By default an 8 mm steel disk strikes at 10, 20, 30 and 40 m/s the 2,000-grain bed of
scenes/default.yaml (the bed is prepared once and cached; minutes on a 2-core machine).
--tiny runs two speeds into a 150-grain bed for a few milliseconds (seconds), for the tests.
Writes DIR/penetration.png and DIR/penetration.csv (default runs/penetration_sweep).
"""
import argparse
import os
import sys

import crater

# scenes/default.yaml's impact without its frames and movie: an 8 mm steel disk into 2,000
# glass disks of 1.5 mm in a box 8 cm wide, stopped when the disk comes to rest.
SCENE = """
name: penetration
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.08, height: 0.2}
walls: {left: true, right: true, bottom: true, top: false}
bed: {size: {kind: mono, diameter: 1.5e-3}, density: 2500, count: 2000, seed: 1}
projectile: {diameter: 8.0e-3, density: 7800, velocity: [0, -20]}
time: {end: 0.05}
output: {interval: 2.5e-4}
"""


def sweep_scene(tiny):
    """The scene every run starts from."""
    scene = crater.Scene.from_yaml(SCENE)
    if tiny:
        scene.set("bed.count", 150).set("projectile.diameter", 6.0e-3)
        scene.set("domain.width", 0.03).set("domain.height", 0.1)
        scene.set("time.end", 4.0e-3).set("output.interval", 5.0e-4)
    return scene


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tiny", action="store_true", help="two speeds, 150 grains, 4 ms")
    parser.add_argument("--out", default=os.path.join("runs", "penetration_sweep"))
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    speeds = [5.0, 10.0] if args.tiny else [10.0, 20.0, 30.0, 40.0]
    os.makedirs(args.out, exist_ok=True)
    depths = []
    for v in speeds:
        scene = sweep_scene(args.tiny).set("projectile.velocity", [0, -v])
        run = crater.run(scene, out=os.path.join(args.out, f"v{v:g}"), threads=args.threads)
        depth = run.summary["projectile"]["max_depth"]
        depths.append(depth)
        print(f"v = {v:5.1f} m/s: max depth {1e3 * depth:.3f} mm ({run.summary['steps']} steps)")
    with open(os.path.join(args.out, "penetration.csv"), "w", encoding="utf-8") as f:
        f.write("speed,max_depth\n")
        for v, d in zip(speeds, depths):
            f.write(f"{v},{d}\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(speeds, [1e3 * d for d in depths], "o-")
    ax.set_xlabel("impact speed [m/s]")
    ax.set_ylabel("largest penetration depth [mm]")
    ax.set_title("Penetration depth against impact speed")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "penetration.png"), dpi=120)
    print(f"-> {os.path.join(args.out, 'penetration.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
