# The full one-at-a-time analysis of the study's Table 2 (docs/sensitivity.md): all nine parameters of
# section 5.1 at two levels around the scene's values, the full preview window (45 ms), three random beds
# (each a settled bed of its own, made once and cached). 19 design points x 3 beds = 57 cases, about
# 57 x 170 s = 2.7 core-hours at 1 thread per case: a cluster job (docs/sensitivity.md has an sbatch
# example). Particle Young's modulus up to 1e8 Pa shortens the Hertz contact time to 3.7e-5 s at 4.7 m/s,
# so dt is lowered for every case to keep 25 steps per contact.
base_scene: ../dual_rasp_preview.yaml
set:
  cameras: []
  output.plots: false
  output.vtk_interval: 0
  time.dt: 1.4e-6
method: oat
parameters:
  particle_E: {key: materials.zirconia.youngs_modulus, levels: [2.5e7, 1.0e8]}
  particle_poisson: {key: materials.zirconia.poisson_ratio, levels: [0.2, 0.4]}
  particle_density: {key: materials.zirconia.density, levels: [5000, 7000]}
  pp_friction: {key: interactions.0.friction, levels: [0.3, 0.7]}
  pp_restitution: {key: interactions.0.restitution, levels: [0.3, 0.7]}
  pp_rolling_friction: {key: interactions.0.rolling_friction, levels: [0.01, 0.1]}
  pt_friction: {key: interactions.1.friction, levels: [0.05, 0.3]}
  pt_restitution: {key: interactions.1.restitution, levels: [0.45, 0.85]}
  pt_rolling_friction: {key: interactions.1.rolling_friction, levels: [0.01, 0.1]}
metrics:
  velocity: metrics.speed.mean
  azimuth_dispersion: metrics.azimuth.std
  elevation_dispersion: metrics.elevation.std
repeats:
  seeds: [2026, 1, 2]
  seed_key: particles.0.fill.seed        # of the bed scene (dual_rasp_bed.yaml) ...
  bed_key: particles.0.file.scene        # ... that this group of the base scene loads
