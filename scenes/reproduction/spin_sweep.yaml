# The seed's figures 3-4: trajectories and final x offset against spin, two beds, five seeds.
#   crater sweep scenes/reproduction/spin_sweep.yaml --out runs/spin
name: spin
scene: spin.yaml
vary:
  - key: bed.size
    column: bed
    values: [{kind: mono, diameter: 0.9e-3}, {kind: uniform, min: 0.7e-3, max: 1.1e-3}]
    labels: [mono, multi]
  - {key: projectile.omega, column: omega, values: [-1000, -500, 0, 500, 1000]}
  - {key: bed.seed, column: seed, range: {from: 1, to: 5, step: 1}}
plot: {kind: spin, x: omega, group: bed, ensemble: seed}
