# Inclined-plane test (Riccobono et al., section 5.2, Figure 8): a light plate with three glued 1 mm
# zirconia particles (a rigid clump) rests on an Al 6061-T6 plate. The plate starts at 8° and tilts at
# 0.2°/s about the x axis; summary.json reports the tilt angle θ at incipient motion (the clump slid
# 0.1 mm along the plate) and μ = tan θ. With μ_pt = 0.154 the study measured 0.154 ± 0.003.
# The sled is placed in the tilted plate's frame: sphere offsets are the plate-frame triangle
# (3 mm circumradius) turned by 8° about x.
name: inclined_plane
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 3.0e-6          # Hertz time of the sled contacts at 1 cm/s is 1.7e-4 s: 55 steps
  duration: 12.55     # 0.05 s at rest, then up to 2.5° of tilt at 0.2°/s
  impact_speed: 0.01  # the sled is placed touching; contacts are persistent, not impacts
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - pair: [zirconia, zirconia]
    restitution: 0.5
    friction: 0.5
    rolling_friction: 0.05
  - pair: [zirconia, al6061]
    restitution: 0.65
    friction: 0.154
    rolling_friction: 0.05
clumps:
  - name: sled
    material: zirconia
    position: [0, -6.958655e-05, 4.9513403e-04]   # plate-frame (0, 0, r) turned by 8°
    spheres:
      - {offset: [3.0e-3, 0, 0], radius: 5.0e-4}
      - {offset: [-1.5e-3, 2.5727917e-03, 3.6158229e-04], radius: 5.0e-4}
      - {offset: [-1.5e-3, -2.5727917e-03, -3.6158229e-04], radius: 5.0e-4}
tools:
  - name: plate
    material: al6061
    plane: {normal: [0, 0, 1]}
    position: [0, 0, 0]
    orientation: {axis: [1, 0, 0], angle_deg: 8}
    motion:
      rotation: {rpm: 0.0333333333333, axis: [1, 0, 0], center: [0, 0, 0], start: 0.05, max_angle_deg: 2.5}
output:
  vtk_interval: 0.25
  restart_interval: 2.0
  progress_interval: 5
experiment:
  inclined_plane: {clump: sled, tool: plate, slip_distance: 1.0e-4}
