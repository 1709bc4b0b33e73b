# Synthetic flight tracks (in still air at 20 °C: Schiller–Naumann drag, C_d scale 1) from the independent
# truth tools/flight_truth.h: 100 flights of 0.5 mm ice spheres launched at 1–4 m/s, −30…60°, seen by one
# camera (x–z plane) at 2000 frames/s for 5–40 frames, Gaussian noise σ = 20 µm per coordinate.
# Regenerate: tools/make_measurements.sh. Walk-through: docs/diagnose.md.
kind: flow_tracks
scene: flow_launch.yaml     # the vacuum baseline: its particle (radius, density) and gravity
data: flow_air_drag.csv
noise_m: 2.0e-5
