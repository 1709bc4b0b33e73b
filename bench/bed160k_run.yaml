# Benchmark (issue 7, scene c): 160000 spheres, the settled 40k bed tiled 2 x 2 (bench/liggghts/beds.py tile),
# Hertz + history + EPSD2, the parameters of issue 7 (mu_pp = 0.3). Steps: --set time.duration=...
name: bench_bed160k_run
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}   # mu_pp of issue 7
  - {pair: [zirconia, al6061], restitution: 0.65, friction: 0.154, rolling_friction: 0.05}
time:
  dt: 5.0e-6
  duration: 0.02
  impact_speed: 0.001   # a settled bed: persistent contacts, no impacts (t_c/dt = 52)
particles:
  - file: {material: zirconia, path: cache/bed160k.csv}
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
  - {name: wall_xmin, material: al6061, plane: {normal: [1, 0, 0]}, position: [-0.07, 0, 0]}
  - {name: wall_xmax, material: al6061, plane: {normal: [-1, 0, 0]}, position: [0.07, 0, 0]}
  - {name: wall_ymin, material: al6061, plane: {normal: [0, 1, 0]}, position: [0, -0.05, 0]}
  - {name: wall_ymax, material: al6061, plane: {normal: [0, -1, 0]}, position: [0, 0.05, 0]}
output:
  vtk_interval: 0
  restart_interval: 0
  progress_interval: 5
