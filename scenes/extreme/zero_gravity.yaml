# A zero-gravity cluster (no walls, free space): a 4 mm steel disk dropped at 5 m/s on a pile of 35 glass disks
# (1.5 mm) in a box. docs/accuracy.md lists the outcome; tests/validation/extreme_case_test.cpp runs it.
name: extreme-zero_gravity
thickness: 1.5e-3
gravity: [0, 0]
contact: {kn: 2.5e+06, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
bodies:
  - {x: 0.00075, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.00225, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.00375, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.00525, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.00675, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.00825, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.00975, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.01125, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.01275, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.01425, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.01575, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.01725, y: 0.00075, radius: 0.00075, density: 2500}
  - {x: 0.0015, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.003, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.0045, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.006, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.0075, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.009, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.0105, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.012, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.0135, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.015, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.0165, y: 0.00204904, radius: 0.00075, density: 2500}
  - {x: 0.00075, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.00225, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.00375, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.00525, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.00675, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.00825, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.00975, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.01125, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.01275, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.01425, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.01575, y: 0.00334808, radius: 0.00075, density: 2500}
  - {x: 0.01725, y: 0.00334808, radius: 0.00075, density: 2500}
projectile: {diameter: 0.004, density: 7800, velocity: [0, -5], x: 0.009075, y: 0.00659808, end_at_stop: false}
time: {end: 0.005}
output: {interval: 0.00025, states: false}
