#!/bin/sh
# Regenerates the synthetic example measurements in scenes/measurements/ from the independent truth
# (tools/drop_truth.h and tools/flight_truth.h via build/make_measurement): 4 drops from 40–100 mm,
# 2000 fps, σ = 20 µm; flight tracks below.
# Usage: tools/make_measurements.sh [BUILD_DIR]   (after cmake --build BUILD_DIR)
set -e
B=${1:-build}
D=$(dirname "$0")/../scenes/measurements
H=0.0405,0.0605,0.0805,0.1005
"$B/make_measurement" "$D/drop_clean.csv" --seed 5 --heights $H                 # e = 0.65 (the study's e_pt), vacuum
"$B/make_measurement" "$D/drop_air_drag.csv" --seed 6 --heights $H --air-density 1.204
"$B/make_measurement" "$D/drop_velocity_dependent.csv" --seed 7 --heights $H --e 0.95 --yield-velocity 0.01
# Flight tracks (kind flow_tracks, tools/flight_truth.h): 100 flights of 0.5 mm ice spheres, one camera's
# x–z plane at 2000 fps, 5–40 frames each, σ = 20 µm; baseline scene flow_launch.yaml (vacuum).
"$B/make_measurement" "$D/flow_clean.csv" --flow 100 --seed 41
"$B/make_measurement" "$D/flow_air_drag.csv" --flow 100 --seed 42 --air-density 1.204
