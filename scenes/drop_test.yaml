# Drop test (Riccobono et al., section 5.2, Figure 9): one 1 mm zirconia sphere falls 50 mm onto an
# Al 6061-T6 plate; summary.json reports e = v'/v of the first bounce (the study's definition).
# With e_pt = 0.65 the simulation must measure 0.65 ± 0.005 (tests/test_calibration.cpp).
name: drop_test
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 1.0e-6          # Hertz contact time at 1 m/s is 6.7e-5 s: 67 steps per contact
  duration: 0.13      # 0.101 s of fall, the bounce, and part of the next flight
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}   # E lowered as DEM practice (docs/physics.md)
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}  # Al 6061-T6 datasheet
interactions:
  - pair: [zirconia, zirconia]
    restitution: 0.5
    friction: 0.5
    rolling_friction: 0.05
  - pair: [zirconia, al6061]
    restitution: 0.65       # the study's drop test, 0.65 ± 0.05
    friction: 0.154         # the study's inclined plane, 0.154 ± 0.003
    rolling_friction: 0.05
particles:
  - list:
      material: zirconia
      spheres:
        - {position: [0, 0, 0.0505], radius: 5.0e-4}   # 50 mm gap between sphere bottom and plate
tools:
  - name: plate
    material: al6061
    plane: {normal: [0, 0, 1]}
    position: [0, 0, 0]
output:
  vtk_interval: 0.005
  restart_interval: 0.05
experiment:
  drop_test: {particle: 0, tool: plate}
