# The seed's figure 1 on the seed-literal mono-sized bed: one 12 mm glass disk at 40 m/s into
# the first bed of penetration_mono_sweep.yaml (same bed keys, so the cached bed is reused), with
# stored states for the figure sheet and a movie:
#   crater run scenes/reproduction/figure1_mono.yaml --out runs/figure1-mono
#   crater render runs/figure1-mono --sheet 0,0.0005,0.002,0.006,0.015 ... (docs/reproduction.md)
name: figure1-mono
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 4.0e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.144, height: 0.25}
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}
bed:
  size: {kind: mono, diameter: 1.5e-3}
  density: 2500
  count: 8030
  seed: 1
projectile:
  diameter: 12.0e-3
  density: 2500
  velocity: [0, -40]
  end_at_stop: false              # show the collapse after the stop too
time: {end: 0.015, dt_fraction: 0.02}
output:
  interval: 2.5e-4                # s: states for the sheet, movie frames
  movie:
    fps: 30
    width: 960
    height: 540
    interval: 2.5e-4              # 60 frames: 2 s of movie for 15 ms
    colour: force
    camera: {mode: window, window: [0.024, 0.0, 0.12, 0.14]}
