# The Dual-Rasp scene on Enceladus: gravity 0.1134 m/s^2 (docs/physics.md, "The study's numbers"; Iess et al. 2007
# mass and a 252.1 km radius), vacuum (the model has no gas drag in any scene). The bed is the same one,
# settled at 1 g (settling at 0.1134 m/s^2 takes 9x longer and gives the same packing of frictional
# spheres); it relaxes elastically by a few nanometres under the lower weight in the first steps.
extends: dual_rasp.yaml
set:
  name: dual_rasp_enceladus
  gravity: [0, 0, -0.1134]
