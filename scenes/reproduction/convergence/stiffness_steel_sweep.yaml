# Convergence of the penetration set-up in the contact stiffness, with a disk that stays
# buried: the 6 mm steel disk (7,800 kg/m^3) at 65 m/s, k_n = 1e6 against 4e6 N/m (the
# study's), both at the study's dt = t_c/50, on the same three bed seeds (the beds are
# settled at each stiffness). The glass disks of stiffness_sweep.yaml rebound from some of
# these beds; the steel disk stays buried on seeds 1-3 (docs/reproduction.md#projectile-density).
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/stiffness_steel_sweep.yaml --jobs 1 --out runs/convergence-stiffness-steel
name: convergence-stiffness-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072             # 12 D x 10 D, 2,008 grains
  bed.count: 2008
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  - {key: contact.kn, column: kn, values: [1.0e6, 4.0e6]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: kn, ensemble: seed}
