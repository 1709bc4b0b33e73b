# Synthetic incline angles from tools/incline_truth.h (tools/make_measurements.sh); docs/diagnose.md, Kind incline.
kind: incline
scene: ../inclined_plane_sphere.yaml
data: incline_rolling.csv
noise_deg: 0.1
