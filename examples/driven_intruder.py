#!/usr/bin/env python3
"""A world stepped by hand: a disk pushed slowly down into a bed at a constant speed, its
velocity set again between every chunk of steps, and the contact force the grains put on
it read from the world's arrays (numpy views of the engine's own, no copies). It comes
down to the surface at --approach, then goes in at --speed for two of its diameters.

    PYTHONPATH=build/python /usr/bin/python3 examples/driven_intruder.py [--tiny] [--out DIR]

Prints depth and vertical force as the intruder goes down and writes DIR/intruder.csv
(default runs/driven_intruder). --tiny uses a 150-grain bed and 0.5 mm (seconds).

At these speeds (v ~ sqrt(g d) = 0.12 m/s for 1.5 mm grains) the bed's push is a train of
collisions, not a steady load: at 0.1 m/s the intruder touches no grain at 60 % of the
chunks' ends, so the contact force at a chunk's end (fy) is a poor sample. The force the
script reports is the chunk's mean, from the momentum the intruder gained since its
velocity was set: F = m (v_end - v_set) / (n dt) - m g.
"""
import argparse
import os
import sys

import numpy as np

import crater

GRAVITY_Y = -9.81  # m/s^2: the scene's gravity, and the share chunk_mean_force_y takes off

# A steel disk of 8 mm just above a bed of 2,000 glass disks of 1.5 mm (scenes/default.yaml's).
SCENE = """
name: intruder
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.08, height: 0.2}
walls: {left: true, right: true, bottom: true, top: false}
bed: {size: {kind: mono, diameter: 1.5e-3}, density: 2500, count: 2000, seed: 1}
projectile: {diameter: 8.0e-3, density: 7800, velocity: [0, -0.2]}
time: {end: 0.05}
""" + f"gravity: [0, {GRAVITY_Y}]\n"


def intruder_scene(tiny):
    scene = crater.Scene.from_yaml(SCENE)
    if tiny:
        scene.set("bed.count", 150).set("domain.width", 0.03).set("domain.height", 0.1)
        scene.set("projectile.diameter", 6.0e-3)
    return scene


def chunk_mean_force_y(world, k, vy_set, steps):
    """The bed's mean vertical force on body k over the last `steps` steps [N]: its momentum
    change since its velocity was set to vy_set, less gravity's share."""
    return world.mass[k] * ((world.vy[k] - vy_set) / (steps * world.dt) - GRAVITY_Y)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tiny", action="store_true")
    parser.add_argument("--speed", type=float, default=0.2, help="driving speed in the bed [m/s]")
    parser.add_argument("--approach", type=float, default=2.0, help="speed down to the surface [m/s]")
    parser.add_argument("--out", default=os.path.join("runs", "driven_intruder"))
    args = parser.parse_args()
    world = crater.World(intruder_scene(args.tiny))
    intruder = world.projectile_ids[0]
    k = world.index_of(intruder)
    depth_wanted = 0.5e-3 if args.tiny else 2.0 * world.radius[k]  # [m]
    chunk = 50
    # Down to the surface at the approach speed, until the first contact.
    while world.contact_force[k] == 0.0:
        world.set_velocity(intruder, (0.0, -args.approach))
        world.step(chunk)
    # Then at the driving speed, its velocity set again every chunk of steps; the force the
    # grains put on it read from the views (the same arrays as the engine's).
    y_contact = float(world.y[k])
    rows = []
    while y_contact - world.y[k] < depth_wanted:
        world.set_velocity(intruder, (0.0, -args.speed))
        world.step(chunk)
        rows.append((world.time, y_contact - world.y[k], world.fx[k], world.fy[k],
                     world.contact_force[k], chunk_mean_force_y(world, k, -args.speed, chunk)))
    os.makedirs(args.out, exist_ok=True)
    table = np.array(rows)
    np.savetxt(os.path.join(args.out, "intruder.csv"), table, delimiter=",",
               header="t,depth,fx,fy,contact_force,fy_chunk_mean", comments="")
    for t, depth, _, fy, _, fy_mean in rows[:: max(1, len(rows) // 10)]:
        print(f"t = {1e3 * t:7.3f} ms  depth = {1e3 * depth:6.3f} mm  "
              f"F_y = {fy_mean:10.4g} N (chunk mean), {fy:10.4g} N (at its end)")
    in_contact = (table[:, 4] > 0).mean()
    mean = table[len(table) // 2:, 5].mean()
    print(f"mean F_y over the second half: {mean:.4g} N; in contact at {100 * in_contact:.0f} % of "
          f"the chunks' ends; {len(rows)} samples -> "
          f"{os.path.join(args.out, 'intruder.csv')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
