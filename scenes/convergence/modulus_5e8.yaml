# Convergence study (README.md): zirconia E = 5e8 Pa instead of 5e7 Pa, on a bed settled at 5e8 Pa,
# dt for the same 25 steps per tooth strike (t_c scales as E^(-2/5): 1.9e-6 x 10^(-0.4)).
extends: ../dual_rasp_preview.yaml
set:
  name: conv_modulus_5e8
  materials.zirconia.youngs_modulus: 5.0e8
  time.dt: 7.6e-7
  particles.0.file.scene: convergence/bed_modulus_5e8.yaml
