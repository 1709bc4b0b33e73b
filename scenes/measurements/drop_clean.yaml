# Synthetic drop test (tools/make_measurements.sh; truth: tools/drop_truth.h): e = 0.65 (the study's e_pt = 0.65 ± 0.05), vacuum.
# 4 drops from 40–100 mm, tracked at 2000 fps with 20 µm Gaussian noise.
kind: drop_test
scene: drop_test_real_modulus.yaml
data: drop_clean.csv
noise_m: 2.0e-5
