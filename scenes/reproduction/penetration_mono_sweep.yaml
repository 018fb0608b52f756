# The seed's figure 2 on the seed-literal mono-sized beds (penetration_mono.yaml, 34 %
# crystalline): depth against impact speed, three diameters, five beds each; the runs of
# penetration_sweep.yaml with mono-sized grains in smaller boxes.
#   crater sweep scenes/reproduction/penetration_mono_sweep.yaml --out runs/penetration-mono
# The box width and grain count follow the diameter (12 D wide, 10 D deep), so that each
# projectile sees the same walls and floor in its own units. The primary study runs on
# 18 D x 15 D, since 12 D x 10 D failed the bed-size rows; these beds stay 12 D x 10 D, and
# their verdicts hold for that size (docs/reproduction.md#are-12-d-x-10-d-beds-large-enough).
name: penetration-mono
scene: penetration_mono.yaml
vary:
  - keys: [projectile.diameter, domain.width, bed.count]
    column: diameter
    values:
      - [6.0e-3, 0.072, 2008]
      - [9.0e-3, 0.108, 4517]
      - [12.0e-3, 0.144, 8030]
  - {key: projectile.velocity, column: speed, range: {from: 5, to: 65, step: 5}, template: "[0, -{}]"}
  - {key: bed.seed, column: seed, range: {from: 1, to: 5, step: 1}}
plot: {kind: penetration, x: speed, group: diameter, ensemble: seed}
