# Base scene of the seed's figures 3 and 4 (docs/reproduction.md): a spinning 8 mm glass
# disk at 30 m/s into a bed of 0.9 mm glass disks. spin_sweep.yaml varies omega, the size
# distribution (mono-sized, or uniform 0.7..1.1 mm) and the bed seed.
name: spin
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 1.0e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.08, height: 0.15}    # 10 projectile diameters
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}
bed:
  size: {kind: mono, diameter: 0.9e-3}
  density: 2500
  count: 4300                     # about 4.2 cm deep (5 D)
  seed: 1
projectile:
  diameter: 8.0e-3
  density: 2500
  velocity: [0, -30]              # m/s (the seed's)
  omega: 0                        # rad/s, counter-clockwise positive
  end_at_stop: true
time:
  end: 0.04                       # s, or the projectile's rest (end_at_stop)
  dt_fraction: 0.1                # t_c / 10, as the penetration study (docs/accuracy.md)
output: {interval: 1.0e-4, states: false}
