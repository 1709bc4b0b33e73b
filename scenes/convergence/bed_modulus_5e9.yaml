# The Dual-Rasp bed settled with E = 5e9 Pa spheres; dt for 20 steps per settling contact.
extends: ../dual_rasp_bed.yaml
set:
  name: dual_rasp_bed_5e9
  materials.zirconia.youngs_modulus: 5.0e9
  time.dt: 5.5e-7
