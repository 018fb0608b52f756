# Convergence of the penetration set-up in the time step: dt = t_c/10 (the study's) against
# t_c/50 at 65 m/s, where overlaps and contact rates are largest, on the same three bed
# seeds. The beds are deposited alike (same seed) but settled at each run's own step, so the
# paired difference is that of the whole set-up. Pass: the 95 % interval of the paired
# relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/time_step_sweep.yaml --out runs/convergence-time-step
# The bed is the base scene's, so these sweeps follow the study's primary bed. On the
# seed-literal mono-sized bed the 6 mm disk rebounds at 65 m/s (seed 1: max depth 0.94 mm,
# then it leaves the bed); on a 10 % uniform bed (1.35-1.65 mm) it reaches 20.1 mm in 60 ms
# (13.6 s wall for the run, bed preparation included).
name: convergence-time-step
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072
  bed.count: 2008
  projectile.velocity: [0, -65]
vary:
  - {key: time.dt_fraction, column: dt_fraction, values: [0.1, 0.02]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: dt_fraction, ensemble: seed}
