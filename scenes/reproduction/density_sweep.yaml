# Projectile density as a studied parameter (docs/reproduction.md#projectile-density): the
# 6 mm disk in glass (2,500 kg/m^3, density ratio 1 with the grains) and in steel (7,800,
# ratio 3.12), at 10, 35 and 65 m/s, on bed seeds 1-5 of the primary bed, at the study's
# set-up (penetration.yaml: k_n = 4e6 N/m, dt = t_c/50, depth and speed rest criteria).
#   crater sweep scenes/reproduction/density_sweep.yaml --jobs 1 --out runs/density
# The bed is 18 D wide and 15 D deep (4,518 grains), the size the steel bed-depth and
# bed-width rows of the convergence study make the study's. 6 mm is the cheapest diameter and
# the one whose glass disk rebounds most often, so the effect of the density shows most. The
# bed does not depend on the projectile (the step follows the lightest grain pair), so the
# two densities meet the same five beds and their depths pair by seed. The seed is the
# slowest axis, so a sweep cut short still holds whole seeds.
name: density
scene: penetration.yaml
set:
  projectile.diameter: 6.0e-3
  domain.width: 0.108             # 18 D
  bed.count: 4518                 # 15 D deep
vary:
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5]}
  - {key: projectile.velocity, column: speed, values: [65, 35, 10], template: "[0, -{}]"}
  - {key: projectile.density, column: density, values: [2500, 7800]}
plot: {kind: penetration, x: speed, group: density, ensemble: seed}
