# Fuzz seed: every key of the reader once (scenes/ covers the usual ones).
#set time.end=0.03
#set bodies[1].vx=-0.5
name: every-key
thickness: 1.5e-3
gravity: [0, -9.81]
contact: {model: linear, kn: 2.5e6, kt_ratio: 0.2857, restitution: 0.5, friction: 0.5, friction_cap: total, onset_correction: false}
domain: {width: 0.24, height: 0.5}
walls: {left: true, right: true, bottom: true, top: false, friction: 0.4, restitution: 0.6, kn: 1e7}
bed:
  size: {kind: discrete, diameters: [1.0e-3, 2.0e-3], fractions: [0.25, 0.75]}
  density: 2500
  count: 1e4
  seed: 18446744073709551615
  preparation: ballistic
  settle_energy: 1e-6
  settle_max_time: 0.2
  cache: false
projectile: {diameter: 12e-3, density: 7800, velocity: [1, -35], omega: 2, rotation: locked, x: 0.12, gap: 1e-3, stop_speed: 0.01, stop_hold: 2e-3, end_at_stop: true}
bodies:
  - {x: 0.01, y: 0.01, radius: 1.0e-3, density: 2500, vx: 1.0, vy: 0.0, omega: 0.0, rotation: free}
  - {x: 0.0125, y: 0.01, radius: 1.0e-3, density: 2500, vx: -1.0, fixed: false}
time: {end: 0.02, dt: auto, dt_fraction: 0.02, integrator: symplectic_euler, max_overlap: 0.1}
output:
  interval: 1.0e-4
  states: true
  frames: {interval: 2.0e-3, width: 1920, height: 1080, colour: force, colormap: magma, force_chains: true, camera: {mode: window, window: [0.01, 0.1, 0.05, 0.13]}}
  movie: {fps: 30, width: 1280, height: 720, interval: 5e-4, colour: speed, colormap: cividis, force_chains: false, camera: {mode: follow, width: 0.04}}
