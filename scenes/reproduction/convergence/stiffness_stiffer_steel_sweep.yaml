# Convergence of the penetration set-up in the contact stiffness, one step stiffer: the 6 mm
# steel disk (7,800 kg/m^3) at 65 m/s, k_n = 4e6 N/m (the study's) against 1.6e7, both at
# the study's dt = t_c/50 (so 1.6e7 takes twice the steps), on the same eight bed seeds.
# stiffness_steel_sweep.yaml found 1e6 about 14 % deeper than 4e6
# (docs/reproduction.md#convergence-of-the-set-up); this row asks whether 4e6 is itself
# converged. The beds are deposited alike and settled at each stiffness. Pass: the 95 %
# interval of the paired relative difference in depth within +-5 %. Eight seeds, as the
# finer time-step row: a 1 um shift of the start moves one run's depth by about 6 %.
#   crater sweep scenes/reproduction/convergence/stiffness_stiffer_steel_sweep.yaml --jobs 1 --out runs/convergence-stiffness-stiffer-steel
name: convergence-stiffness-stiffer-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072             # 12 D x 10 D, 2,008 grains
  bed.count: 2008
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  - {key: contact.kn, column: kn, values: [4.0e6, 1.6e7]}
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8]}
plot: {kind: convergence, x: kn, ensemble: seed}
