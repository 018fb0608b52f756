# The seed's figures 3-4: trajectories and final x offset against spin, five seeds, on the
# primary bed (spin.yaml: uniform 0.81-0.99 mm, w = 10 %). The seed-literal beds (mono-sized,
# and the seed's uniform 0.7-1.1 mm) are spin_mono_sweep.yaml.
#   crater sweep scenes/reproduction/spin_sweep.yaml --out runs/spin
name: spin
scene: spin.yaml
vary:
  - key: bed.size
    column: bed
    values: [{kind: uniform, min: 0.81e-3, max: 0.99e-3}]
    labels: [w10]
  - {key: projectile.omega, column: omega, values: [-1000, -500, 0, 500, 1000]}
  - {key: bed.seed, column: seed, range: {from: 1, to: 5, step: 1}}
plot: {kind: spin, x: omega, group: bed, ensemble: seed}
