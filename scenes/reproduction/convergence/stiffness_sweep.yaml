# Convergence of the penetration set-up in the contact stiffness: k_n = 1e6 N/m (the study's)
# against 4e6 N/m at 65 m/s, where overlaps reach a third of a grain radius, on the same three
# bed seeds (dt = t_c/10 follows k_n; the beds are settled at each stiffness). Pass: the 95 %
# interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/stiffness_sweep.yaml --out runs/convergence-stiffness
# The bed is the base scene's, so these sweeps follow the study's primary bed. On the
# seed-literal mono-sized bed the 6 mm disk rebounds at 65 m/s (seed 1: max depth 0.94 mm,
# then it leaves the bed); on a 10 % uniform bed (1.35-1.65 mm) it reaches 20.1 mm in 60 ms
# (13.6 s wall for the run, bed preparation included).
name: convergence-stiffness
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072
  bed.count: 2008
  projectile.velocity: [0, -65]
vary:
  - {key: contact.kn, column: kn, values: [1.0e6, 4.0e6]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: kn, ensemble: seed}
