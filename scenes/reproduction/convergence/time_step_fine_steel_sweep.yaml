# Convergence of the penetration set-up in the time step, one step finer: the 6 mm steel disk
# (7,800 kg/m^3) at 65 m/s, dt = t_c/50 (the study's) against t_c/100, both at the study's
# k_n = 4e6 N/m, on the same eight bed seeds. time_step_steel_sweep.yaml found t_c/10 5 %
# deeper than t_c/50 (docs/reproduction.md#convergence-of-the-set-up); this row asks whether
# t_c/50 is itself converged. The beds are deposited alike and settled at each run's own
# step. Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
# Eight seeds, not three: a 1 um shift of the start moves one run's depth by about 6 %
# (perturbation_steel_sweep.yaml), so +-5 % at 95 % needs about eight pairs.
#   crater sweep scenes/reproduction/convergence/time_step_fine_steel_sweep.yaml --jobs 1 --out runs/convergence-time-step-fine-steel
name: convergence-time-step-fine-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072             # 12 D x 10 D, 2,008 grains
  bed.count: 2008
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  - {key: time.dt_fraction, column: dt_fraction, values: [0.02, 0.01]}
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8]}
plot: {kind: convergence, x: dt_fraction, ensemble: seed}
