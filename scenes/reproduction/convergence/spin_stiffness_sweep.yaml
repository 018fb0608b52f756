# Convergence of the spin set-up in the contact stiffness: the 8 mm disk at 30 m/s spinning
# at -1000 and +1000 rad/s (the largest drifts) on the study's bed (15 D x 7.5 D, 9,675
# grains), k_n = 1e6 N/m (this row failed, so spin.yaml uses 4e6 and t_c/50) against
# 4e6 N/m, both at dt = t_c/10, on the same three bed seeds (the beds are settled at each
# stiffness). The spin claim rests on the drift offset(-1000) - offset(+1000) of each seed;
# the report gives the paired relative differences of the depths and of the final x offset,
# plots/analysis.md gives the drift row too (plot_sweep.py pairs omega = -1000 with +1000); pass: the 95 % interval within +-5 %.
#   crater sweep scenes/reproduction/convergence/spin_stiffness_sweep.yaml --jobs 1 --out runs/convergence-spin-stiffness
name: convergence-spin-stiffness
scene: ../spin.yaml
set:
  time.dt_fraction: 0.1           # t_c/10: the step this row was measured at
vary:
  - {key: contact.kn, column: kn, values: [1.0e6, 4.0e6]}
  - {key: projectile.omega, column: omega, values: [-1000, 1000]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: kn, group: omega, ensemble: seed}
