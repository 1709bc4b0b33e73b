# A small cutter scene for the LIGGGHTS parity test (tests/test_liggghts_parity.cpp, docs/scale-out.md):
# 600 zirconia spheres rain into a 22 x 12 mm tray and settle for 40 ms (a bed about 5 mm deep); then a
# flat paddle (a box tool, 12 x 4 x 2 mm, 18 mm up) starts turning at 1200 rpm about y and plunges 10 mm at
# 0.25 m/s into the bed, and turns on in place for the last 20 ms. It exercises what an export must carry:
# a random fill, planes, a mesh tool whose rotation and translation start late and whose translation
# stops at its max_travel (three LIGGGHTS `run` segments), the loads, and the flow metrics (grains the
# paddle throws up through z = 9 mm, 4 mm above the bed). Small enough for CI:
# 10 000 steps.
name: liggghts_paddle_small
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 1.0e-5
  duration: 0.1
  impact_speed: 1.2          # paddle tips 0.75 m/s + 0.25 m/s plunge, and the grains they throw
  min_steps_per_contact: 6  # 7 at the floor: coarse, but the same steps in both codes (the parity, not e, is tested)
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}
  - {pair: [zirconia, al6061], restitution: 0.65, friction: 0.154, rolling_friction: 0.05}
particles:
  - fill:
      material: zirconia
      box: {min: [-0.0105, -0.0055, 0.0], max: [0.0105, 0.0055, 0.016]}
      count: 600
      radius: {uniform: {min: 6.0e-4, max: 8.0e-4}}
      seed: 22
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
  - {name: wall_xmin, material: al6061, plane: {normal: [1, 0, 0]}, position: [-0.011, 0, 0]}
  - {name: wall_xmax, material: al6061, plane: {normal: [-1, 0, 0]}, position: [0.011, 0, 0]}
  - {name: wall_ymin, material: al6061, plane: {normal: [0, 1, 0]}, position: [0, -0.006, 0]}
  - {name: wall_ymax, material: al6061, plane: {normal: [0, -1, 0]}, position: [0, 0.006, 0]}
  - name: paddle
    material: al6061
    box: {size: [0.012, 0.004, 0.002]}
    position: [0, 0, 0.011]
    motion:
      rotation: {rpm: 1200, axis: [0, 1, 0], start: 0.04}
      translation: {velocity: [0, 0, -0.2], start: 0.04, max_travel: 0.003}
output:
  vtk_interval: 0.001
  load_interval: 0.001
  restart_interval: 0.04
  plots: false
metrics:
  window: {start: 0.04, stop: 0.1}
  surface: {point: [0, 0, 0.009], normal: [0, 0, 1]}
  frame: {forward: [1, 0, 0], up: [0, 0, 1]}
  ground_height: 0
