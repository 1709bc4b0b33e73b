# Global screening of the nine parameters (docs/sensitivity.md): Morris elementary effects, 10
# trajectories picked from 100 for spread (Campolongo et al. 2007), 4 levels, over the same ranges as the
# one-at-a-time analysis (dual_rasp_full.yaml), two beds. 10 x (9 + 1) = 100 points x 2 beds = 200 cases
# of the 45 ms preview, about 9.5 core-hours: a cluster job.
base_scene: ../dual_rasp_preview.yaml
set:
  cameras: []
  output.plots: false
  output.vtk_interval: 0
  time.dt: 1.4e-6
method: morris
morris: {trajectories: 10, levels: 4, candidates: 100, seed: 2026}
parameters:
  particle_E: {key: materials.zirconia.youngs_modulus, range: [2.5e7, 1.0e8], scale: log}
  particle_poisson: {key: materials.zirconia.poisson_ratio, range: [0.2, 0.4]}
  particle_density: {key: materials.zirconia.density, range: [5000, 7000]}
  pp_friction: {key: interactions.0.friction, range: [0.3, 0.7]}
  pp_restitution: {key: interactions.0.restitution, range: [0.3, 0.7]}
  pp_rolling_friction: {key: interactions.0.rolling_friction, range: [0.01, 0.1]}
  pt_friction: {key: interactions.1.friction, range: [0.05, 0.3]}
  pt_restitution: {key: interactions.1.restitution, range: [0.45, 0.85]}
  pt_rolling_friction: {key: interactions.1.rolling_friction, range: [0.01, 0.1]}
metrics:
  velocity: metrics.speed.mean
  azimuth_dispersion: metrics.azimuth.std
  elevation_dispersion: metrics.elevation.std
repeats:
  seeds: [2026, 1]
  seed_key: particles.0.fill.seed
  bed_key: particles.0.file.scene
