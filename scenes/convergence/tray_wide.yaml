# Convergence study (README.md): the preview in a 100 x 26 mm tray (its own bed) instead of 80 x 18 mm:
# 10 mm more bed beyond each cutter's outer side, 4 mm more on each side of the cutters' width.
extends: ../dual_rasp_preview.yaml
set:
  name: conv_tray_wide
  particles.0.file.scene: convergence/bed_tray_wide.yaml
  tools.5: {name: wall_xmin, material: al6061, box: {size: [0.002, 0.030, 0.012]}, position: [-0.051, 0, 0.006]}
  tools.6: {name: wall_xmax, material: al6061, box: {size: [0.002, 0.030, 0.012]}, position: [0.051, 0, 0.006]}
  tools.7: {name: wall_ymin, material: al6061, box: {size: [0.104, 0.002, 0.012]}, position: [0, -0.014, 0.006]}
  tools.8: {name: wall_ymax, material: al6061, box: {size: [0.104, 0.002, 0.012]}, position: [0, 0.014, 0.006]}
