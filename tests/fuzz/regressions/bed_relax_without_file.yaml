# Prepares (and caches) a 16,000-grain bed of 1.5 mm kt_ratio: 0.2857, restitution: 0.5, friction: 0.5}
domain: {width: 0.24, height: 0.5}
walls: {left: true, right: true, bottom: true, top: false}
bed:
  size: {kind: mono, diameter: 1.5e-3}
  density: 2500
  relax: 16000
  seed: 1
time: {end: 1.0e-3}
output: {interval: 5.0e-4}
