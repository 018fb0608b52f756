# How far two runs that differ by almost nothing drift apart: the 6 mm steel disk at 65 m/s
# at the study's set-up (k_n = 4e6 N/m, t_c/50), started at the middle of the bed and 1 um
# (1/6000 D) to the right of it, on the same three bed seeds (the bed is the same). The
# time-step rows change a run's depth by 2-12 % in either sign whether the step is halved
# or divided by five (docs/reproduction.md#convergence-of-the-set-up); if this row shows the
# same spread, the paired differences measure the runs' sensitivity, not the step.
#   crater sweep scenes/reproduction/convergence/perturbation_steel_sweep.yaml --jobs 1 --out runs/convergence-perturbation-steel
name: convergence-perturbation-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.072             # 12 D x 10 D, 2,008 grains
  bed.count: 2008
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  - {key: projectile.x, column: x, values: [0.036, 0.036001]}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: x, ensemble: seed}
