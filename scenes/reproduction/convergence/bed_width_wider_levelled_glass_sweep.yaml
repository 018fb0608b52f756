# Whether 40.5 D wide is wide enough, where 27 D is not (bed_width_levelled_glass_sweep.yaml):
# the 12 mm glass disk at 65 m/s on a levelled bed at the study's depth (levelled at 168 mm,
# 14 D of grains) 40.5 D wide (40,653 grains) against 60.75 D wide (60,980 grains, 1.5x
# wider again), bed seeds 1-18 less seed 14: 17 pairs. A seed deposits a different bed in
# each box, so the pairs share the seed. Its 40.5 D runs of seeds 1-5 are those of
# bed_width_levelled_glass_sweep.yaml. Seed 14's 60.75 D deposit has a column top at 167.2 mm,
# below the level, and its preparation refuses the level, so the row leaves seed 14 out.
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_width_wider_levelled_glass_sweep.yaml --jobs 2 --out runs/convergence-bed-width-wider-levelled
name: convergence-bed-width-wider-levelled-glass
scene: ../penetration.yaml
set:
  projectile.diameter: 12.0e-3
  projectile.velocity: [0, -65]
  domain.height: 0.25
  bed.level: 0.168
vary:
  # [domain.width, bed.count]
  - keys: [domain.width, bed.count]
    column: bed_width
    values: [[0.486, 40653], [0.729, 60980]]
    labels: [40.5D, 60.75D]
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 16, 17, 18]}
plot: {kind: convergence, x: bed_width, ensemble: seed}
