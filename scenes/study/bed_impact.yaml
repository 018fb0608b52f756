# The bed part of `crater study convergence`: a 6 mm steel disk at 5 m/s into a small bed
# of 800 glass disks (1.5 mm), for 10 ms, so that a whole ladder of
# time steps and several bed seeds run in minutes. docs/accuracy.md shows the results.
name: study-bed-impact
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.045, height: 0.1}
walls: {left: true, right: true, bottom: true, top: false}
bed:
  size: {kind: mono, diameter: 1.5e-3}
  density: 2500
  count: 800
  seed: 1
projectile:
  diameter: 6.0e-3
  density: 7800
  velocity: [0, -5]
time: {end: 0.01}                 # s: the projectile is still sinking slowly then; both depths are read at the end
output: {interval: 5.0e-4, states: false}
