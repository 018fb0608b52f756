# The seed's figure 2 for the 12 mm glass disk on the box the width rows converge to: 40.5 D
# wide (40,653 grains, levelled at 168 mm: 14 D of grains, 37,330-37,420 left). At 65 m/s
# the study's 18 D box leaves the depth about 14 % short of a box this wide or wider
# (docs/reproduction.md#convergence-of-the-set-up, the rows "bed width, wider, levelled" and
# "bed width, study box against the widest"). Speeds 5-65 m/s, bed seeds 1-5: 65 runs. The
# 12 mm disk is the one diameter that stays buried on every primary bed, so its fits are the
# ones a wider box can change; the 6 and 9 mm disks stay on penetration_sweep.yaml.
# Its 65 m/s runs are the 40.5 D runs of bed_width_levelled_glass_sweep.yaml (the same scene).
#   crater sweep scenes/reproduction/penetration_wide_sweep.yaml --jobs 2 --out runs/penetration-wide
name: penetration-wide
scene: penetration.yaml
set:
  projectile.diameter: 12.0e-3
  domain.width: 0.486
  domain.height: 0.25
  bed.count: 40653
  bed.level: 0.168
vary:
  - {key: projectile.velocity, column: speed, range: {from: 5, to: 65, step: 5}, template: "[0, -{}]"}
  - {key: bed.seed, column: seed, range: {from: 1, to: 5, step: 1}}
plot: {kind: penetration, x: speed, ensemble: seed}
