# Convergence of the penetration set-up in bed size, on the study's own case: the 12 mm glass
# disk at 65 m/s, the deepest runs of figure 2, on the study's bed (18 D wide, 15 D deep,
# 18,068 grains) and on a bed 1.5x wider and 1.5x deeper (27 D x 22.5 D, 40,653 grains, in a
# box 0.4 m high to hold it), at the study's k_n = 4e6 N/m and t_c/50, on eight bed seeds.
# A seed deposits a different bed in each box, so the pairs share the seed, not the grains.
# Pass: the 95 % interval of the paired relative difference in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_size_glass_sweep.yaml --jobs 2 --out runs/convergence-bed-size-glass
name: convergence-bed-size-glass
scene: ../penetration.yaml
set:
  projectile.diameter: 12.0e-3
  projectile.velocity: [0, -65]
vary:
  # [domain.width, domain.height, bed.count]: 18 D x 15 D, 27 D x 22.5 D
  - keys: [domain.width, domain.height, bed.count]
    column: bed_size
    values: [[0.216, 0.25, 18068], [0.324, 0.4, 40653]]
    labels: [study, larger]
  - {key: bed.seed, column: seed, values: [1, 2, 3, 4, 5, 6, 7, 8]}
plot: {kind: convergence, x: bed_size, ensemble: seed}
