# Convergence of the penetration set-up in bed width and depth: the 6 mm disk (the cheapest
# of the study's diameters) at 35 and 65 m/s on the study's bed (12 D wide, 10 D deep) and
# on beds 1.5x wider, 1.5x deeper and both, on the same three bed seeds. The report
# (plots/analysis.md) gives each set-up's paired relative difference in depth against the
# study's with its 95 % interval; pass: within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_size_sweep.yaml --out runs/convergence-bed-size
# The bed is the base scene's, so these sweeps follow the study's primary bed. On the
# seed-literal mono-sized bed the 6 mm disk rebounds at 65 m/s (seed 1: max depth 0.94 mm,
# then it leaves the bed); on a 10 % uniform bed (1.35-1.65 mm) it reaches 20.1 mm in 60 ms
# (13.6 s wall for the run, bed preparation included).
name: convergence-bed-size
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
vary:
  # [domain.width, bed.count]: 12 D x 10 D, 18 D x 10 D, 12 D x 15 D, 18 D x 15 D
  - keys: [domain.width, bed.count]
    column: bed_size
    values: [[0.072, 2008], [0.108, 3012], [0.072, 3012], [0.108, 4518]]
    labels: [study, wide, deep, wide_deep]
  - {key: projectile.velocity, column: speed, values: [35, 65], template: "[0, -{}]"}
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: bed_size, group: speed, ensemble: seed}
