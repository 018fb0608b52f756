# How far two spin runs that differ by almost nothing drift apart: the 8 mm disk at 30 m/s
# spinning at -1000 and +1000 rad/s on the spin bed (15 D x 7.5 D, 9,675 grains) at
# k_n = 1e6 N/m and t_c/10, started at the middle of the bed and 1 um (1/8000 D) to the
# right of it, on the same three bed seeds (the bed is the same). The spin stiffness and
# time-step rows change the drift offset(-1000) - offset(+1000) by about a third; if this row
# shows the same spread, their paired differences measure the runs' sensitivity.
#   crater sweep scenes/reproduction/convergence/spin_perturbation_sweep.yaml --jobs 1 --out runs/convergence-spin-perturbation
name: convergence-spin-perturbation
scene: ../spin.yaml
set:
  contact.kn: 1.0e6               # N/m and t_c/10: the reference set-up of the spin rows
  time.dt_fraction: 0.1
vary:
  - {key: projectile.x, column: x, values: [0.06, 0.060001]}
  - {key: projectile.omega, column: omega, values: [-1000, 1000]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: x, group: omega, ensemble: seed}
