# Whether a 27 D wide box is wide enough, where the study's 18 D box is not
# (bed_size_levelled_split_glass_sweep.yaml): the 12 mm glass disk at 65 m/s on a levelled
# bed at the study's depth (levelled at 168 mm, 14 D of grains) 27 D wide (27,102 grains)
# against 40.5 D wide (40,653 grains, 1.5x wider again), bed seeds 1-5. A seed deposits a
# different bed in each box, so the pairs share the seed.
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_width_levelled_glass_sweep.yaml --jobs 2 --out runs/convergence-bed-width-levelled
name: convergence-bed-width-levelled-glass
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
    values: [[0.324, 27102], [0.486, 40653]]
    labels: [27D, 40.5D]
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5]}
plot: {kind: convergence, x: bed_width, ensemble: seed}
