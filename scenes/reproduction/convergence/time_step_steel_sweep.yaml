# Convergence of the penetration set-up in the time step, with a disk that stays buried: the
# 6 mm steel disk (7,800 kg/m^3) at 65 m/s, dt = t_c/10 against t_c/50 (the study's), both at
# the study's k_n = 4e6 N/m, on the same three bed seeds. The glass disks of
# time_step_sweep.yaml rebound from some of these beds, so their pairs mix two outcomes; the
# steel disk stays buried on seeds 1-3 (docs/reproduction.md#projectile-density). The beds
# are deposited alike and settled at each run's own step. Pass: the 95 % interval of the
# paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/time_step_steel_sweep.yaml --jobs 1 --out runs/convergence-time-step-steel
name: convergence-time-step-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072             # 12 D x 10 D, 2,008 grains
  bed.count: 2008
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  - {key: time.dt_fraction, column: dt_fraction, values: [0.1, 0.02]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: dt_fraction, ensemble: seed}
