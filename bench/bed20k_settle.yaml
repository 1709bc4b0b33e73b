# Benchmark bed generation (20000 spheres of 1 mm): loose random fill, then settling at dt = 5 µs.
# Fast and approximate (15 steps per impact at the fill's free-fall speed): it only has to produce a
# settled packing for the timed run, bed20k_run.yaml. bench/run.sh caches the result in bench/cache/.
name: bench_bed20k_settle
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
  duration: 1.0e-4
  impact_speed: 0.5
  min_steps_per_contact: 15
particles:
  - fill:
      material: zirconia
      box: {min: [-0.025, -0.0175, 0.0], max: [0.025, 0.0175, 0.021]}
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
  kinetic_energy_per_particle: 1.0e-11
  max_time: 2.0
  check_interval: 0.005
