# The regolith bed of the Dual-Rasp scenes: monodisperse 1 mm zirconia spheres (the study's validation
# material, section 5.2) in an 80 x 18 mm Al 6061-T6 tray, settled under 1 g. The Dual-Rasp scenes load
# its final particles (`particles: - file: {scene: dual_rasp_bed.yaml}`); `sandbox run` makes it once and
# caches it (sandbox/run/bed_cache.h), so every design is cut from the same bit-identical bed.
#
# Size: the tray covers the footprint of two 44 mm cutters 48 mm apart at up to 10 mm depth (chords
# [-42, -6] and [6, 42] mm) and their 12 mm width with 3 mm on each side. Random loose fill (solid fraction
# 0.30) of a 20 mm layer, which settles to a bed about 10 mm deep (the "top centimetre" the sampler cuts).
name: dual_rasp_bed
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  # Settling only needs a stable integration, not resolved collisions: 20 steps per Hertz contact at the
  # 0.63 m/s of a 20 mm fall (zirconia on the Al floor), well inside the Rayleigh limit (0.3 x 3.0e-5 s).
  dt: 3.5e-6
  duration: 0.001
  impact_speed: 0.63
  min_steps_per_contact: 20
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - pair: [zirconia, zirconia]
    restitution: 0.5
    friction: 0.5
    rolling_friction: 0.05
  - pair: [zirconia, al6061]
    restitution: 0.65     # measured in the study (drop test), e_pt = 0.65 +- 0.05
    friction: 0.154       # measured in the study (inclined plane), mu_pt = 0.154 +- 0.003
    rolling_friction: 0.05
particles:
  - fill:
      material: zirconia
      box: {min: [-0.040, -0.009, 0.0], max: [0.040, 0.009, 0.020]}
      packing_fraction: 0.30
      radius: 5.0e-4
      seed: 2026
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
  - {name: wall_xmin, material: al6061, plane: {normal: [1, 0, 0]}, position: [-0.040, 0, 0]}
  - {name: wall_xmax, material: al6061, plane: {normal: [-1, 0, 0]}, position: [0.040, 0, 0]}
  - {name: wall_ymin, material: al6061, plane: {normal: [0, 1, 0]}, position: [0, -0.009, 0]}
  - {name: wall_ymax, material: al6061, plane: {normal: [0, -1, 0]}, position: [0, 0.009, 0]}
settle:
  kinetic_energy_per_particle: 1.0e-12   # mean speed ~0.8 mm/s for a 3.1e-6 kg sphere
  max_time: 1.0
  check_interval: 0.002
output:
  vtk_interval: 0
  restart_interval: 0
