# Inclined-plane test with a body that can roll: one 1 mm zirconia sphere (a one-sphere clump) on the
# Al 6061-T6 plate of scenes/inclined_plane.yaml, starting at 2° and tilting at 0.2°/s about x. With
# EPSD2 rolling resistance (Ai et al. 2011) the sphere rests until the gravity moment m g sin θ r exceeds
# the plastic rolling moment μ_r r m g cos θ, i.e. tan θ = μ_r (2.862° for μ_r = 0.05), then rolls with
# s̈ = 5/7 g (sin θ − μ_r cos θ). `sandbox diagnose` uses it for the rolling_resistance cause, which
# the three-sphere sled cannot reveal (a clump of three spheres on a plane does not roll).
# The sphere is placed in the tilted plate's frame: plate-frame (0, 0, r) turned by 2° about x.
name: inclined_plane_sphere
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 3.0e-6
  duration: 6.05       # 0.05 s at rest, then up to 1.2° of tilt at 0.2°/s
  impact_speed: 0.01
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
  - name: ball
    material: zirconia
    position: [0, -1.744975e-05, 4.996954e-04]   # plate-frame (0, 0, r) turned by 2°
    spheres:
      - {offset: [0, 0, 0], radius: 5.0e-4}
tools:
  - name: plate
    material: al6061
    plane: {normal: [0, 0, 1]}
    position: [0, 0, 0]
    orientation: {axis: [1, 0, 0], angle_deg: 2}
    motion:
      rotation: {rpm: 0.0333333333333, axis: [1, 0, 0], center: [0, 0, 0], start: 0.05, max_angle_deg: 1.2}
output:
  vtk_interval: 0.25
  restart_interval: 2.0
  progress_interval: 5
experiment:
  inclined_plane: {clump: ball, tool: plate, slip_distance: 1.0e-4}
