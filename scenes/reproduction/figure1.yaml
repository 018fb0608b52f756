# The seed's figure 1 (impact, penetration, collapse): one 12 mm glass disk at 40 m/s into
# the first primary bed of the 12 mm disk (uniform 1.35-1.65 mm), 18 D wide and 15 D deep,
# the bed size the convergence rows make the penetration study's, with stored states for the
# figure sheet and a movie
# (figure1_mono.yaml is the same disk on the seed-literal mono-sized bed of the mono study,
# 12 D x 10 D):
#   crater run scenes/reproduction/figure1.yaml --out runs/figure1
#   crater render runs/figure1 --sheet 0,0.0005,0.002,0.006,0.015 ... (docs/reproduction.md)
name: figure1
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {kn: 4.0e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.216, height: 0.25}   # 18 D
walls: {left: true, right: true, bottom: true, top: false, friction: 0.5}
bed:
  size: {kind: uniform, min: 1.35e-3, max: 1.65e-3}
  density: 2500
  count: 18068                   # 15 D deep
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
    camera: {mode: window, window: [0.060, 0.06, 0.156, 0.20]}   # the impact, 8 D by 11.7 D
