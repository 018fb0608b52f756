# Convergence of the penetration set-up in the contact stiffness: k_n = 1e6 N/m (this sweep
# failed, so the study uses 4e6 and t_c/50) against 4e6 N/m at 65 m/s,
# where overlaps reach a third of a grain radius, on the same three bed seeds, both at
# t_c/10 (the beds are settled at each stiffness). Pass: the 95 % interval of the paired
# relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/stiffness_sweep.yaml --out runs/convergence-stiffness
# The bed is the base scene's, so these sweeps follow the study's primary bed. The 9 mm disk
# (12 D x 10 D bed, 4,517 grains): on this bed at 65 m/s the 6 mm disk rebounds on seeds 2
# and 3 (final depth -10 and -41 mm: above the surface) and the 9 mm disk on seeds 1 and 2
# (-33 and -76 mm), so the pairs mix outcomes; docs/reproduction.md#convergence-of-the-set-up.
name: convergence-stiffness
scene: ../penetration.yaml
set:
  time.dt_fraction: 0.1           # t_c/10: the step this row was measured at
  projectile.diameter: 9.0e-3
  domain.width: 0.108
  bed.count: 4517
  projectile.velocity: [0, -65]
vary:
  - {key: contact.kn, column: kn, values: [1.0e6, 4.0e6]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: kn, ensemble: seed}
