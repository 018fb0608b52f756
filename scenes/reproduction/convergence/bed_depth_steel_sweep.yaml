# Convergence of the penetration set-up in bed depth, with a disk that stays buried: the 6 mm
# steel disk (7,800 kg/m^3) at 65 m/s on the study's bed (12 D wide, 10 D deep, 2,008
# grains) and on a bed 1.5x deeper (3,012 grains), at the study's k_n = 4e6 N/m and t_c/50,
# on the same three bed seeds. The steel disk reaches 43-45 mm, 2.9-3.6 D above the floor
# of the study's bed on seeds 1-3 (docs/reproduction.md#projectile-density), so this row
# asks whether the floor limits it. Pass: the 95 % interval of the paired relative difference
# in depth within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_depth_steel_sweep.yaml --jobs 1 --out runs/convergence-bed-depth-steel
name: convergence-bed-depth-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  # [domain.width, bed.count]: 12 D x 10 D, 12 D x 15 D
  - keys: [domain.width, bed.count]
    column: bed_size
    values: [[0.072, 2008], [0.072, 3012]]
    labels: [study, deep]
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: bed_size, ensemble: seed}
