# The core engine's acceptance case: a 12 mm steel disk at 35 m/s into the 16,000-grain
# bed of scenes/bed.yaml (same bed parameters, so the prepared bed is shared), run until
# the projectile has stopped.
name: impact16k
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.24, height: 0.5}
walls: {left: true, right: true, bottom: true, top: false}
bed:
  size: {kind: mono, diameter: 1.5e-3}
  density: 2500
  count: 16000
  seed: 1
projectile:
  diameter: 12.0e-3
  density: 7800
  velocity: [0, -35]
time: {end: 0.1}
output:
  interval: 5.0e-4
  frames: {interval: 2.5e-3, width: 1280, height: 720, colour: force}
