# The seed's figures 3-4 on the seed-literal beds (spin_mono.yaml): trajectories and final x
# offset against spin on the mono-sized bed (34 % crystalline) and the seed's multi-sized bed
# (uniform 0.7-1.1 mm, w = 22 %, 1.7 % crystalline), five seeds each.
#   crater sweep scenes/reproduction/spin_mono_sweep.yaml --out runs/spin-mono
name: spin-mono
scene: spin_mono.yaml
vary:
  - key: bed.size
    column: bed
    values: [{kind: mono, diameter: 0.9e-3}, {kind: uniform, min: 0.7e-3, max: 1.1e-3}]
    labels: [mono, multi]
  - {key: projectile.omega, column: omega, values: [-1000, -500, 0, 500, 1000]}
  - {key: bed.seed, column: seed, range: {from: 1, to: 5, step: 1}}
plot: {kind: spin, x: omega, group: bed, ensemble: seed}
