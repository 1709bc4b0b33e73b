# The tiny sweep of the tests (seconds): one-at-a-time over two particle-tool parameters of the bounce
# scene, two random fills. `sandbox sweep scenes/sweeps/tiny.yaml -o OUT -j 2`.
base_scene: bounce.yaml
method: oat
parameters:
  pt_restitution: {key: interactions.1.restitution, levels: [0.45, 0.85]}
  pt_friction: {key: interactions.1.friction, levels: [0.05, 0.3]}
  pp_friction: {key: interactions.0.friction, levels: [0.3, 0.7]}
metrics:
  velocity: metrics.speed.mean
  elevation: metrics.elevation.mean
  elevation_dispersion: metrics.elevation.std
repeats:
  seeds: [1, 2]
  seed_key: particles.0.fill.seed
