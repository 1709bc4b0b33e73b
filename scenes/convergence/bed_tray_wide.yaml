# The Dual-Rasp bed in a 100 x 26 mm tray instead of 80 x 18 mm (the same 20 mm loose fill).
extends: ../dual_rasp_bed.yaml
set:
  name: dual_rasp_bed_wide
  particles.0.fill.box: {min: [-0.050, -0.013, 0.0], max: [0.050, 0.013, 0.020]}
  tools.1.position: [-0.050, 0, 0]
  tools.2.position: [0.050, 0, 0]
  tools.3.position: [0, -0.013, 0]
  tools.4.position: [0, 0.013, 0]
