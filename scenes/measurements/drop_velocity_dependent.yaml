# Synthetic drop test (tools/make_measurements.sh; truth: tools/drop_truth.h): e(v) = 0.95 · Thornton(v, v_y = 0.01 m/s).
# 4 drops from 40–100 mm, tracked at 2000 fps with 20 µm Gaussian noise.
kind: drop_test
scene: drop_test_real_modulus.yaml
data: drop_velocity_dependent.csv
noise_m: 2.0e-5
