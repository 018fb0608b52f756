# The seed's figure 2: depth against impact speed, three diameters, five beds each, on the
# primary beds (penetration.yaml: uniform 1.35-1.65 mm, 4.4 % crystalline). The seed-literal
# mono-sized beds are penetration_mono_sweep.yaml.
#   crater sweep scenes/reproduction/penetration_sweep.yaml --out runs/penetration
# The box width and grain count follow the diameter (18 D wide, 15 D deep), so that each
# projectile sees the same walls and floor in its own units. 18 D x 15 D is the larger bed of
# the steel bed-width and bed-depth rows, which failed at 12 D x 10 D
# (docs/reproduction.md#convergence-of-the-set-up); the 12 D x 10 D table is
# docs/data/penetration_12x10.csv.
name: penetration
scene: penetration.yaml
vary:
  - keys: [projectile.diameter, domain.width, bed.count]
    column: diameter
    values:
      - [6.0e-3, 0.108, 4518]
      - [9.0e-3, 0.162, 10163]
      - [12.0e-3, 0.216, 18068]
  - {key: projectile.velocity, column: speed, range: {from: 5, to: 65, step: 5}, template: "[0, -{}]"}
  - {key: bed.seed, column: seed, range: {from: 1, to: 5, step: 1}}
plot: {kind: penetration, x: speed, group: diameter, ensemble: seed}
