# Fuzz seed: the Hertz law's keys (the ones the linear seed cannot hold with it).
name: hertz-keys
contact: {model: hertz, youngs_modulus: 6.3e10, poisson: 0.24, restitution: 0.5, friction: 0.5}
domain: {width: 0.1, height: 0.1}
walls: {friction: 0.4, restitution: 0.6}
projectile: {diameter: 6e-3, velocity: [0, -20]}
time: {end: 0.001, impact_speed: 25}
