# A scene with flow metrics that runs in well under a second, for the sweep tests (tests/test_sweep.cpp)
# and for trying sweep files: 40 zirconia spheres at random places (the fill seed) all thrown down and
# forward at 1.6 m/s onto the aluminium floor; they bounce up through the measurement plane at z = 3 mm.
# The rebound speed depends on the particle-tool restitution, the rebound angle on the particle-tool
# friction (sliding impacts: the tangential speed drops by mu (1 + e) v_n), and particles that meet on the
# way up feel the particle-particle parameters.
name: sweep_bounce
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time: {dt: 2.0e-6, duration: 0.012, impact_speed: 1.6, min_steps_per_contact: 25}
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.5, rolling_friction: 0.05}
  - {pair: [zirconia, al6061], restitution: 0.65, friction: 0.154, rolling_friction: 0.05}
particles:
  - fill:
      material: zirconia
      box: {min: [-0.006, -0.006, 0.004], max: [0.006, 0.006, 0.010]}
      count: 40
      radius: 5.0e-4
      seed: 1
      velocity: [0.6, 0, -1.5]
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
metrics:
  window: {start: 0.0, stop: 0.012}
  surface: {point: [0, 0, 0.003], normal: [0, 0, 1]}
  frame: {forward: [1, 0, 0], up: [0, 0, 1]}
  histogram_bins: 10
  ground_height: 0.0
output: {plots: false, vtk_interval: 0, restart_interval: 0.004}
