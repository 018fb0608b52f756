# Convergence of the penetration set-up in bed width, with a disk that stays buried: the 6 mm
# steel disk (7,800 kg/m^3) at 65 m/s on the study's bed (12 D wide, 10 D deep, 2,008
# grains) and on a bed 1.5x wider (18 D, 3,012 grains), at the study's k_n = 4e6 N/m and
# t_c/50, on the same three bed seeds: do the side walls, 6 D from the axis, limit the depth
# or the sideways path? Pass: the 95 % interval of the paired relative difference in depth
# within +-5 %.
#   crater sweep scenes/reproduction/convergence/bed_width_steel_sweep.yaml --jobs 2 --out runs/convergence-bed-width-steel
name: convergence-bed-width-steel
scene: ../penetration.yaml
set:
  projectile.diameter: 6.0e-3
  projectile.density: 7800
  projectile.velocity: [0, -65]
vary:
  # [domain.width, bed.count]: 12 D x 10 D, 18 D x 10 D
  - keys: [domain.width, bed.count]
    column: bed_size
    values: [[0.072, 2008], [0.108, 3012]]
    labels: [study, wide]
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: convergence, x: bed_size, ensemble: seed}
