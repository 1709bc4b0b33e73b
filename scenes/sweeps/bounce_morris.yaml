# Morris screening of the bounce scene (seconds per case): a small example of the global method,
# `sandbox sweep scenes/sweeps/bounce_morris.yaml -o OUT -j 2` (5 trajectories x 5 points = 25 points x 2 fills = 50 cases).
base_scene: bounce.yaml
method: morris
morris: {trajectories: 5, levels: 4, candidates: 40, seed: 1}
parameters:
  pt_restitution: {key: interactions.1.restitution, range: [0.45, 0.85]}
  pt_friction: {key: interactions.1.friction, range: [0.05, 0.3]}
  pp_restitution: {key: interactions.0.restitution, range: [0.3, 0.7]}
  pp_friction: {key: interactions.0.friction, range: [0.3, 0.7]}
metrics:
  velocity: metrics.speed.mean
  elevation: metrics.elevation.mean
  elevation_dispersion: metrics.elevation.std
repeats:
  seeds: [1, 2]
  seed_key: particles.0.fill.seed
