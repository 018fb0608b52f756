# Convergence of the spin set-up in bed depth and width: the 8 mm disk at 30 m/s spinning at
# -1000 and +1000 rad/s (the largest drifts) on a bed 10 D wide and about 5 D deep (every
# row failed, so spin.yaml uses the largest, 15 D x 7.5 D)
# and on beds 1.5x deeper, 1.5x wider and both, on the same three bed seeds. The report gives
# the paired relative differences of the depths and of the final x offset; pass: within +-5 %.
#   crater sweep scenes/reproduction/convergence/spin_bed_sweep.yaml --out runs/convergence-spin-bed
name: convergence-spin-bed
scene: ../spin.yaml
set:
  contact.kn: 1.0e6               # N/m and t_c/10: the set-up this row was measured at
  time.dt_fraction: 0.1
vary:
  # [domain.width, bed.count]: 10 D x 5 D, 10 D x 7.5 D, 15 D x 5 D, 15 D x 7.5 D
  - keys: [domain.width, bed.count]
    column: bed_size
    values: [[0.08, 4300], [0.08, 6450], [0.12, 6450], [0.12, 9675]]
    labels: [study, deep, wide, wide_deep]
  - {key: projectile.omega, column: omega, values: [-1000, 1000]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: bed_size, group: omega, ensemble: seed}
