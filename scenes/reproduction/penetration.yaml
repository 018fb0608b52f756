# Base scene of the seed's figure 2 (docs/reproduction.md): a glass disk shot straight down
# into a bed of glass disks of 1.5 mm mean diameter, uniform in 1.35-1.65 mm (w = 10 %: 4.4 %
# of the bulk grains crystalline against 34 % for mono-sized grains, docs/reproduction.md#bed-structure).
# The seed-literal mono-sized bed is penetration_mono.yaml. penetration_sweep.yaml varies the speed
# (5..65 m/s), the diameter (with the box and the grain count scaled with it) and the bed
# seed. Parameters the seed does not give are chosen in docs/reproduction.md#parameters.
name: penetration
thickness: 1.5e-3                 # m (one grain diameter)
gravity: [0, -9.81]               # m/s^2
contact:
  kn: 4.0e6                       # N/m: x4 the 1e6 that the convergence sweep did not
                                  # show converged (docs/reproduction.md#convergence-of-the-set-up);
                                  # overlaps 0.12-0.15 of a grain radius at 65 m/s (9 mm disk)
  kt_ratio: 0.2857                # k_t / k_n
  restitution: 0.5
  friction: 0.5
domain: {width: 0.216, height: 0.25}   # 18 projectile diameters wide (12 mm): the bed-width
                                       # row failed at 12 D (docs/reproduction.md#convergence-of-the-set-up)
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}
bed:
  size: {kind: uniform, min: 1.35e-3, max: 1.65e-3}   # primary bed: w = 10 % around 1.5 mm
  density: 2500                   # kg/m^3 (glass)
  count: 18068                    # 15 projectile diameters deep (12 mm): the bed-depth row
                                  # failed at 10 D (the same section)
  seed: 1
projectile:
  diameter: 12.0e-3               # m
  density: 2500                   # kg/m^3 (glass, as the grains)
  velocity: [0, -35]              # m/s
  omega: 0
  stop_depth_change: 0.01         # at rest once the depth stays within 0.01 D (0.12 mm for 12 mm) ...
  stop_depth_window: 5.0e-3       # s ... for 5 ms (the stop time is the window's start): a 6 mm
                                  # disk at 5 m/s sinks 0.06 D in the 5 ms to 35 ms, then stays
                                  # within 0.011 D; at 65 m/s it sinks >= 0.047 D per 5 ms to 60 ms
                                  # (both at k_n = 1e6, t_c/10)
  end_at_stop: true               # the run ends there, or 2 ms after the speed falls below 5 cm/s,
time:
  end: 0.06                       # s, or here (the 6 mm disk at 65 m/s still moves at 60 ms)
  dt_fraction: 0.02               # dt = t_c / 50: t_c / 10 was not shown converged (the same
                                  # section); the limit is 0.19 t_c
output:
  interval: 2.5e-4                # s
  states: false                   # 195 runs: no stored states (render one run by hand)
