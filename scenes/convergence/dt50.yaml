# Convergence study (README.md): the preview at 50 steps per tooth strike instead of 25.
extends: ../dual_rasp_preview.yaml
set:
  name: conv_dt50
  time.dt: 9.5e-7
