# Convergence study (README.md): zirconia E = 5e9 Pa, on a bed settled at 5e9 Pa, 25 steps per strike.
extends: ../dual_rasp_preview.yaml
set:
  name: conv_modulus_5e9
  materials.zirconia.youngs_modulus: 5.0e9
  time.dt: 3.0e-7
  particles.0.file.scene: convergence/bed_modulus_5e9.yaml
