# The default sensitivity sweep (docs/sensitivity.md): one-at-a-time, as the study's Table 2, over the
# four contact parameters of the Dual-Rasp preview scene, at the study's measured particle-tool values
# (e_pt 0.65, mu_pt 0.154) and the scene's particle-particle values as the base point. Sized to finish in
# under 15 minutes on 2 cores: 9 cases of a shortened preview (35 ms, cuttings counted until 30 ms), one
# bed, no camera, no VTK series, run as `build/sandbox sweep scenes/sweeps/dual_rasp_default.yaml -o OUT -j 2`.
# docs/sensitivity.md gives the settings of the full analysis (all nine parameters, repeats, Morris).
base_scene: ../dual_rasp_preview.yaml
set:
  cameras: []
  output.plots: false
  output.vtk_interval: 0
  output.restart_interval: 0.01
  time.duration: 0.035
  metrics.window.stop: 0.03
method: oat
parameters:
  pt_restitution: {key: interactions.1.restitution, levels: [0.45, 0.85]}
  pt_friction: {key: interactions.1.friction, levels: [0.05, 0.3]}
  pp_restitution: {key: interactions.0.restitution, levels: [0.3, 0.7]}
  pp_friction: {key: interactions.0.friction, levels: [0.3, 0.7]}
metrics:
  # The study's three metrics (Table 2 columns): velocity magnitude, azimuth and elevation dispersion.
  velocity: metrics.speed.mean
  azimuth_dispersion: metrics.azimuth.std
  elevation_dispersion: metrics.elevation.std
