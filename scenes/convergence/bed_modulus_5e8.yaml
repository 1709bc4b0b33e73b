# The Dual-Rasp bed settled with E = 5e8 Pa spheres (a bed settled at 5e7 Pa is not at rest at 5e8 Pa:
# its overlaps push it apart). dt keeps 20 steps per settling contact: t_c scales as E^(-2/5).
extends: ../dual_rasp_bed.yaml
set:
  name: dual_rasp_bed_5e8
  materials.zirconia.youngs_modulus: 5.0e8
  time.dt: 1.39e-6
