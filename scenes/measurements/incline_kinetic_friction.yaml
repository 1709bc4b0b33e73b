# Synthetic slides s(t) of the sled from tools/incline_truth.h (tools/make_measurements.sh), 250 fps, 10 µm.
kind: incline
scene: ../inclined_plane.yaml
data: incline_kinetic_friction.csv
noise_m: 1.0e-5
