# A settled bed of 20 000 monodisperse 1 mm zirconia spheres in a 50 × 35 mm box with an Al 6061-T6
# floor and walls (the study's validation material, section 5.2). Random loose fill (solid fraction
# ≈ 0.27), then settling under gravity until the mean kinetic energy per particle is below 1e-12 J
# (≈ 0.8 mm/s). particles_final.csv of this run is a pre-settled bed that other scenes load with
# `particles: - file: {path: ...}`.
name: settled_bed
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 1.4e-6          # Hertz time of a 0.68 m/s impact (free fall across the fill box) / 51
  duration: 0.001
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
particles:
  - fill:
      material: zirconia
      box: {min: [-0.025, -0.0175, 0.0], max: [0.025, 0.0175, 0.024]}
      count: 20000
      radius: 5.0e-4
      seed: 1
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
  - {name: wall_xmin, material: al6061, plane: {normal: [1, 0, 0]}, position: [-0.025, 0, 0]}
  - {name: wall_xmax, material: al6061, plane: {normal: [-1, 0, 0]}, position: [0.025, 0, 0]}
  - {name: wall_ymin, material: al6061, plane: {normal: [0, 1, 0]}, position: [0, -0.0175, 0]}
  - {name: wall_ymax, material: al6061, plane: {normal: [0, -1, 0]}, position: [0, 0.0175, 0]}
settle:
  kinetic_energy_per_particle: 1.0e-12
  max_time: 1.0
  check_interval: 0.002
output:
  vtk_interval: 0
  restart_interval: 0
