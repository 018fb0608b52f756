# The README's scene: an 8 mm steel disk hits a bed of 2,000 glass disks (1.5 mm) at
# 20 m/s. The bed is prepared once and cached; frames and a movie go into runs/default.
name: default
thickness: 1.5e-3                 # m
gravity: [0, -9.81]               # m/s^2
contact:
  kn: 2.5e6                       # N/m
  kt_ratio: 0.2857                # k_t / k_n
  restitution: 0.5
  friction: 0.5
domain: {width: 0.08, height: 0.2}
walls: {left: true, right: true, bottom: true, top: false}
bed:
  size: {kind: mono, diameter: 1.5e-3}
  density: 2500                   # kg/m^3 (glass)
  count: 2000
  seed: 1
projectile:
  diameter: 8.0e-3                # m
  density: 7800                   # kg/m^3 (steel)
  velocity: [0, -20]              # m/s
  omega: 0                        # rad/s
time:
  end: 0.05                       # s (the run ends earlier when the projectile stops)
output:
  interval: 2.5e-4                # s: trajectory, energy, stored states
  frames: {interval: 2.0e-3, width: 1280, height: 720, colour: force}
  movie: {fps: 30, width: 1280, height: 720, interval: 2.5e-4}
