# Base scene of the seed's figures 3 and 4 (docs/reproduction.md): a spinning 8 mm glass
# disk at 30 m/s into a bed of glass disks of 0.9 mm mean diameter, uniform in 0.81-0.99 mm
# (w = 10 %, the bed chosen in docs/reproduction.md#bed-structure: 4.4 % crystalline on the
# penetration study's bed, against 34 % for mono-sized grains). spin_sweep.yaml varies omega
# and the bed seed; the seed-literal beds (mono-sized, and the seed's uniform 0.7-1.1 mm) are
# spin_mono.yaml and spin_mono_sweep.yaml.
name: spin
thickness: 1.5e-3
gravity: [0, -9.81]
# k_n = 4e6 N/m and t_c/50: the spin stiffness and time-step rows failed at 1e6 and t_c/10
# (docs/reproduction.md#convergence-of-the-set-up).
contact: {kn: 4.0e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.12, height: 0.15}    # 15 projectile diameters: the larger bed of the
                                       # spin-bed convergence sweep, since the 10 D x 5 D one failed
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}
bed:
  size: {kind: uniform, min: 0.81e-3, max: 0.99e-3}   # primary bed: w = 10 % around 0.9 mm
  density: 2500
  count: 9675                     # about 6.3 cm deep (7.5 D)
  seed: 1
projectile:
  diameter: 8.0e-3
  density: 2500
  velocity: [0, -30]              # m/s (the seed's)
  omega: 0                        # rad/s, counter-clockwise positive
  stop_depth_change: 0.01         # at rest once the depth stays within 0.01 D (0.08 mm) for
  stop_depth_window: 5.0e-3       # s 5 ms, as penetration.yaml (the stop time is the window's start)
  end_at_stop: true               # the run ends there, or 2 ms after the speed falls below 5 cm/s,
time:
  end: 0.04                       # s, or here
  dt_fraction: 0.02               # t_c / 50, as the penetration study
output: {interval: 1.0e-4, states: false}
