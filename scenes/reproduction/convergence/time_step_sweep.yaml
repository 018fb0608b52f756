# Convergence of the penetration set-up in the time step: dt = t_c/10 (this sweep failed, so
# the study uses t_c/50 and k_n = 4e6) against t_c/50 at 65 m/s, where
# overlaps and contact rates are largest, on the same three bed seeds, both at k_n = 1e6.
# The beds are deposited alike (same seed) but settled at each run's own step, so the paired
# difference is that of the whole set-up. Pass: the 95 % interval of the paired relative
# difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/time_step_sweep.yaml --out runs/convergence-time-step
# The bed is the base scene's, so these sweeps follow the study's primary bed. The 9 mm disk
# (12 D x 10 D bed, 4,517 grains): on this bed at 65 m/s the 6 mm disk rebounds on seeds 2
# and 3 (final depth -10 and -41 mm: above the surface) and the 9 mm disk on seeds 1 and 2
# (-33 and -76 mm), so the pairs mix outcomes; docs/reproduction.md#convergence-of-the-set-up.
name: convergence-time-step
scene: ../penetration.yaml
set:
  contact.kn: 1.0e6               # N/m: the stiffness this row was measured at
  projectile.diameter: 9.0e-3
  domain.width: 0.108
  bed.count: 4517
  projectile.velocity: [0, -65]
vary:
  - {key: time.dt_fraction, column: dt_fraction, values: [0.1, 0.02]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: dt_fraction, ensemble: seed}
