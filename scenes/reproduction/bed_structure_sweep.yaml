# Bed structure against polydispersity (docs/reproduction.md, Bed structure): the penetration
# study's grains (penetration.yaml: 1.5 mm mean diameter, the same deposition and settling),
# 8,030 of them in a 0.144 m box (the 12 mm disk's 12 D x 10 D bed, pinned below), with mono
# grains, uniform diameters in [d(1-w), d(1+w)] for w = 2, 5, 10 and 20 %, and a 50:50 by
# number mix of 1.25 and 1.75 mm (ratio 1.4, mean 1.5 mm).
#   crater sweep scenes/reproduction/bed_structure_sweep.yaml --out runs/bed-structure
# Each run stops before the projectile reaches the bed (0.35 mm of its 0.5 mm gap): the table's
# packing_fraction, coordination, rattler_fraction, psi6 and crystalline_fraction columns are
# the prepared beds'.
name: bed-structure
scene: penetration.yaml
set:
  domain.width: 0.144             # m: the 12 D x 10 D bed the table was measured on (8,030 grains)
  bed.count: 8030
  contact.kn: 1.0e6               # N/m and t_c/10: the set-up the table was measured at
  time.dt_fraction: 0.1
  time.end: 1.0e-5
vary:
  - key: bed.size
    column: bed
    values:
      - {kind: mono, diameter: 1.5e-3}
      - {kind: uniform, min: 1.47e-3, max: 1.53e-3}
      - {kind: uniform, min: 1.425e-3, max: 1.575e-3}
      - {kind: uniform, min: 1.35e-3, max: 1.65e-3}
      - {kind: uniform, min: 1.2e-3, max: 1.8e-3}
      - {kind: discrete, diameters: [1.25e-3, 1.75e-3], fractions: [0.5, 0.5]}
    labels: [mono, w02, w05, w10, w20, bi14]
  - {key: bed.seed, column: seed, values: [1, 2, 3]}
plot: {kind: none}
