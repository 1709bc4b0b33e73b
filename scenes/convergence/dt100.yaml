# Convergence study (README.md): the preview at 100 steps per tooth strike instead of 25.
extends: ../dual_rasp_preview.yaml
set:
  name: conv_dt100
  time.dt: 4.75e-7
