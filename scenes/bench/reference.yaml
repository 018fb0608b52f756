# The performance reference problem (INTERFACES.md, the performance issue): 16,000
# mono-sized 1.5 mm glass disks in a 0.24 m box, a 12 mm steel disk hitting at 35 m/s,
# 20,000 steps of dt = 7.4e-8 s (t_c/50 with the textbook t_c, as in the LAMMPS deck).
# summary.json's particle_steps_per_s counts the impact phase only.
name: reference
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e6, kt_ratio: 0.2857142857142857, restitution: 0.5, friction: 0.5}
domain: {width: 0.24, height: 0.5}
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5, restitution: 0.5}
bed:
  size: {kind: mono, diameter: 1.5e-3}
  density: 2500
  count: 16000
  seed: 1
projectile:
  diameter: 12.0e-3
  density: 7800
  velocity: [0, -35]
  end_at_stop: false
time:
  end: 1.48e-3        # 20,000 steps
  dt: 7.4e-8
output:
  interval: 1.0e-4
  states: false
