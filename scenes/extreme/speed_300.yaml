# A 300 m/s impact on the default contact (k_n = 2.5e6 N/m): the overlap passes half a
# radius and the run must stop with exit 3, naming the pair and what k_n or dt would do: a 4 mm steel disk dropped at 300 m/s on a pile of 35 glass disks
# (1.5 mm) in a box. docs/accuracy.md lists the outcome; tests/validation/extreme_case_test.cpp runs it.
name: extreme-speed_300
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e+06, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.01802, height: 0.5}
walls: {left: true, right: true, bottom: true, top: false}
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
projectile: {diameter: 0.004, density: 7800, velocity: [0, -300], x: 0.009075, y: 0.00619808, end_at_stop: false}
time: {end: 0.0001}
output: {interval: 1e-05, states: false}
