# Two glass disks colliding head-on in free space: restitution 0.5, so each comes back
# at half its speed; run `crater check` to see the contact time and step.
name: two-disks
thickness: 1.5e-3
gravity: [0, 0]
contact: {kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
bodies:
  - {x: -0.8e-3, y: 0.0, radius: 0.75e-3, density: 2500, vx: 1.0}
  - {x: 0.8e-3, y: 0.0, radius: 0.75e-3, density: 2500, vx: -1.0}
time: {end: 2.0e-4}
output: {interval: 1.0e-5}
