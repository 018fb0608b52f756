# Which of the two dimensions of bed_size_levelled_glass_sweep.yaml moves the depth: the
# 12 mm glass disk at 65 m/s on the study's levelled bed (18 D wide, levelled at 168 mm,
# 14 D of grains) against one only 1.5x deeper (18 D wide, 27,102 grains levelled at 258 mm,
# 21.5 D) and one only 1.5x wider (27 D wide, 27,102 grains levelled at 168 mm), each under
# bed seeds 1-3. A seed deposits a different bed in each box, so the pairs share the seed.
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_size_levelled_split_glass_sweep.yaml --jobs 2 --out runs/convergence-bed-size-levelled-split
name: convergence-bed-size-levelled-split-glass
scene: ../penetration.yaml
set:
  projectile.diameter: 12.0e-3
  projectile.velocity: [0, -65]
vary:
  # [domain.width, domain.height, bed.count, bed.level]
  - keys: [domain.width, domain.height, bed.count, bed.level]
    column: bed_size
    values: [[0.216, 0.25, 18068, 0.168], [0.216, 0.4, 27102, 0.258], [0.324, 0.25, 27102, 0.168]]
    labels: [study, deeper, wider]
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: bed_size, ensemble: seed}
