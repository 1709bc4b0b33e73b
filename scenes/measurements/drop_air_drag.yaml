# Synthetic drop test (tools/make_measurements.sh; truth: tools/drop_truth.h): e = 0.65 in still air, rho_f = 1.204 kg/m^3.
# 4 drops from 40–100 mm, tracked at 2000 fps with 20 µm Gaussian noise.
kind: drop_test
scene: drop_test_real_modulus.yaml
data: drop_air_drag.csv
noise_m: 2.0e-5
