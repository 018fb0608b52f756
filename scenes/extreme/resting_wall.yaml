# One glass disk (1.5 mm) resting on the floor for a million steps: it starts just touching
# and must settle to the static overlap m g / k_n and stay there, with no creep and no jitter.
# tests/validation/extreme_case_test.cpp steps it 1e6 times and bounds the drift and speed.
name: extreme-resting_wall
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.01, height: 0.01}
walls: {left: false, right: false, bottom: true, top: false}
bodies:
  - {x: 0.005, y: 0.75e-3, radius: 0.75e-3, density: 2500}
time: {end: 0.0885}     # s: 1e6 steps of dt = t_c/50 = 8.84e-8 s (disk on the wall)
output: {interval: 1.0e-3, states: false}
