# Convergence study (README.md): neighbour skin 1 mm instead of 0.5 mm.
extends: ../dual_rasp_preview.yaml
set:
  name: conv_skin_1mm
  neighbor_skin: 1.0e-3
