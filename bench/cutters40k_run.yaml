# Benchmark (issue 7, scene b): the settled 40000-sphere bed with two counter-rotating toothed cutters.
# The default generated cutter (assets/cutter_default.stl, 44 mm tip circle, 12 mm wide, 3 rows of 12
# teeth) at 2000 rpm, axes along y, plunging at 10 mm/s, already 3.5 mm deep at t = 0: the spheres that
# overlap the cutters there are removed from the bed beforehand (bench/liggghts/beds.py carve), so this
# bed, cache/bed40k_cutters.csv, is the one LIGGGHTS reads too. The tray (70 x 50 mm) is too small for
# the Dual-Rasp layout (axes 48 mm apart), so the two cutters are staggered: left at x = -12 mm, y = -9 mm,
# right at x = +12 mm, y = +9 mm (a 6 mm gap between their faces); they overlap in x but not in y.
# Turning like the Dual-Rasp pair: left about -y, right about +y (bottoms moving towards x = 0).
# bench/liggghts.sh sets the axis height (--set tools.N.position) from the bed's top; the default below
# is for a 10.6 mm bed. Steps: --set time.duration=...
name: bench_cutters40k_run
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}   # mu_pp of issue 7
  - {pair: [zirconia, al6061], restitution: 0.65, friction: 0.154, rolling_friction: 0.05}
time:
  dt: 5.0e-6            # the issue's dt for every scene; a tooth tip moves 23 um per step
  duration: 0.005
  impact_speed: 4.7     # tooth tips: pi x 44 mm x 2000 rpm / 60 = 4.6 m/s
  min_steps_per_contact: 8
particles:
  - file: {material: zirconia, path: cache/bed40k_cutters.csv}
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
  - {name: wall_xmin, material: al6061, plane: {normal: [1, 0, 0]}, position: [-0.035, 0, 0]}
  - {name: wall_xmax, material: al6061, plane: {normal: [-1, 0, 0]}, position: [0.035, 0, 0]}
  - {name: wall_ymin, material: al6061, plane: {normal: [0, 1, 0]}, position: [0, -0.025, 0]}
  - {name: wall_ymax, material: al6061, plane: {normal: [0, -1, 0]}, position: [0, 0.025, 0]}
  # Cutter frame: axis = local +z (docs/cutter-geometry.md); +90 deg about x takes local z to world -y.
  - name: cutter_left
    material: al6061
    mesh: {file: ../assets/cutter_default.stl, units: mm}
    position: [-0.012, -0.009, 0.0291]
    orientation: {axis: [1, 0, 0], angle_deg: 90}
    motion:
      rotation: {rpm: 2000, axis: [0, -1, 0]}
      translation: {velocity: [0, 0, -0.01], max_travel: 0.005}
  - name: cutter_right
    material: al6061
    mesh: {file: ../assets/cutter_default.stl, units: mm}
    position: [0.012, 0.009, 0.0291]
    orientation: {axis: [1, 0, 0], angle_deg: -90}
    motion:
      rotation: {rpm: 2000, axis: [0, 1, 0]}
      translation: {velocity: [0, 0, -0.01], max_travel: 0.005}
output:
  vtk_interval: 0
  restart_interval: 0
  progress_interval: 5
  load_interval: 1.0    # longer than any run: tool_loads.csv gets one row, the mean over all steps
