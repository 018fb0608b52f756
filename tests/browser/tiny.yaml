# The browser test's run: 300 glass disks hit by a 6 mm steel disk at 10 m/s, 40 stored
# states. Small enough to prepare and run in a few seconds.
name: tiny
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.04, height: 0.08}
walls: {left: true, right: true, bottom: true, top: false}
bed:
  size: {kind: mono, diameter: 2.0e-3}
  density: 2500
  count: 300
  seed: 1
projectile:
  diameter: 6.0e-3
  density: 7800
  velocity: [0, -10]
time:
  end: 0.01
output:
  interval: 2.5e-4
