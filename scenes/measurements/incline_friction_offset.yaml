# Synthetic incline angles from tools/incline_truth.h (tools/make_measurements.sh); docs/diagnose.md, Kind incline.
kind: incline
scene: ../inclined_plane.yaml
data: incline_friction_offset.csv
noise_deg: 0.1
