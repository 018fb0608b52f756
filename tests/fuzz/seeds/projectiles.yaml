# Fuzz seed: a list of projectiles, a normal size distribution, anchors and block styles.
#set projectile[1].x=0.3
#set output.frames.camera.mode=domain
name: two.projectiles_1
domain: &box {width: 0.5, height: 0.8}
bed:
  size:
    kind: normal
    min: 1e-3
    max: 3e-3
    mean: 2e-3
    sigma: 5e-4
  count: 500
projectile:
  - diameter: 1e-2
    x: 0.1
    y: 0.5
  - {diameter: 2e-2, x: 0.3, y: 0.5, velocity: [0, -20], rotation: driven}
time:
  dt: 1e-6
  end: .5
