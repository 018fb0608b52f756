# Convergence of the penetration set-up in bed size on levelled beds: the 12 mm glass disk at
# 65 m/s, as bed_size_glass_sweep.yaml, but each bed scraped flat (bed.level) below its
# lowest column top, so that the disk meets the same flat surface in both boxes and the row
# compares sizes, not surfaces: the study's box (18 D wide) levelled at 168 mm (14 D of
# grains) and a box 1.5x wider levelled at 258 mm (21.5 D), each under every bed seed.
# A seed deposits a different bed in each box, so the pairs share the seed, not the grains.
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_size_levelled_glass_sweep.yaml --jobs 2 --out runs/convergence-bed-size-levelled-glass
name: convergence-bed-size-levelled-glass
scene: ../penetration.yaml
set:
  projectile.diameter: 12.0e-3
  projectile.velocity: [0, -65]
vary:
  # [domain.width, domain.height, bed.count, bed.level]: 18 D x 14 D, 27 D x 21.5 D
  - keys: [domain.width, domain.height, bed.count, bed.level]
    column: bed_size
    values: [[0.216, 0.25, 18068, 0.168], [0.324, 0.4, 40653, 0.258]]
    labels: [study, larger]
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8]}
plot: {kind: convergence, x: bed_size, ensemble: seed}
