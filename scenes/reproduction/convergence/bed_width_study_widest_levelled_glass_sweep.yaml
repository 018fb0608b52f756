# How far from its converged value the study's box leaves the depth: the 12 mm glass disk
# at 65 m/s on a levelled bed at the study's depth (levelled at 168 mm, 14 D of grains),
# 18 D wide (the study's width, 18,068 grains) against 60.75 D wide (60,980 grains), the
# width past which the depth no longer grows (bed_width_wider_levelled_glass_sweep.yaml),
# bed seeds 1-18 less 14 (as that row). A seed deposits a different bed in each box, so the
# pairs share the seed.
# Its runs are those two rows' own: the 18 D runs of seeds 1-8 are the study box of
# bed_size_levelled_glass_sweep.yaml, the 60.75 D runs those of the wider width row.
#   crater sweep scenes/reproduction/convergence/bed_width_study_widest_levelled_glass_sweep.yaml --jobs 2 --out runs/convergence-bed-width-study-widest-levelled
name: convergence-bed-width-study-widest-levelled-glass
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
    values: [[0.216, 18068], [0.729, 60980]]
    labels: [18D, 60.75D]
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 16, 17, 18]}
plot: {kind: convergence, x: bed_width, ensemble: seed}
