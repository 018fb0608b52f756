# Whether the side walls' friction is what the width of bed_size_levelled_glass_sweep.yaml
# acts through: the 12 mm glass disk at 65 m/s on the study's levelled bed (18 D wide,
# levelled at 168 mm) with walls of mu = 0.5, as the study has, against frictionless walls
# (mu = 0 in preparation and impact, so each seed deposits its bed again), bed seeds 1-8.
# If the frictionless 18 D box goes as deep as the 27 D one, the walls' friction carries
# the width's effect; if it goes as deep as the frictional 18 D box, the width acts by itself.
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/wall_friction_levelled_glass_sweep.yaml --jobs 2 --out runs/convergence-wall-friction-levelled
name: convergence-wall-friction-levelled-glass
scene: ../penetration.yaml
set:
  projectile.diameter: 12.0e-3
  projectile.velocity: [0, -65]
  bed.level: 0.168
vary:
  - {key: walls.friction, column: walls, values: [0.5, 0], labels: [study, frictionless]}
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8]}
plot: {kind: convergence, x: walls, ensemble: seed}
