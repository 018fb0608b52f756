# The seed-literal case of the seed's figures 3 and 4 (docs/reproduction.md): spin.yaml with
# the seed's mono-sized bed of 0.9 mm glass disks, a polycrystal (34 % of the bulk grains
# crystalline, docs/reproduction.md#bed-structure), in place of the primary 10 % uniform bed;
# every other key is the primary scene's. spin_mono_sweep.yaml varies omega, the size
# distribution (mono-sized, or the seed's uniform 0.7..1.1 mm) and the bed seed.
name: spin-mono
thickness: 1.5e-3
gravity: [0, -9.81]
# k_n = 4e6 N/m and t_c/50: the spin stiffness and time-step rows failed at 1e6 and t_c/10
# (docs/reproduction.md#convergence-of-the-set-up).
contact: {kn: 4.0e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.12, height: 0.15}    # 15 projectile diameters: the larger bed of the
                                       # spin-bed convergence sweep, since the 10 D x 5 D one failed
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}
bed:
  size: {kind: mono, diameter: 0.9e-3}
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
