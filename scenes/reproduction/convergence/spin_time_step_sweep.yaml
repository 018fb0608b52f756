# Convergence of the spin set-up in the time step: the 8 mm disk at 30 m/s spinning at
# -1000 and +1000 rad/s on the study's bed (15 D x 7.5 D, 9,675 grains), dt = t_c/10 (this
# row failed, so spin.yaml uses t_c/50 and k_n = 4e6) against t_c/50, both at k_n = 1e6 N/m,
# on the same three bed seeds. The beds are deposited alike and settled at each run's own
# step. The t_c/10 runs are the same scenes as spin_stiffness_sweep.yaml's k_n = 1e6 runs.
# Pass: the 95 % interval of the paired relative difference within +-5 %.
#   crater sweep scenes/reproduction/convergence/spin_time_step_sweep.yaml --jobs 1 --out runs/convergence-spin-time-step
name: convergence-spin-time-step
scene: ../spin.yaml
set:
  contact.kn: 1.0e6               # N/m: the stiffness this row was measured at
vary:
  - {key: time.dt_fraction, column: dt_fraction, values: [0.1, 0.02]}
  - {key: projectile.omega, column: omega, values: [-1000, 1000]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: dt_fraction, group: omega, ensemble: seed}
