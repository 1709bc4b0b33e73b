# Convergence study (README.md): neighbour skin 0.25 mm instead of 0.5 mm (the list is exact either
# way; only the order of the force sums changes, and with it the chaotic paths).
extends: ../dual_rasp_preview.yaml
set:
  name: conv_skin_0p25mm
  neighbor_skin: 2.5e-4
