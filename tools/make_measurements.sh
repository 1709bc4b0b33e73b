#!/bin/sh
# Regenerates the synthetic example measurements in scenes/measurements/ from the independent truth
# (tools/drop_truth.h, tools/flight_truth.h and tools/incline_truth.h via build/make_measurement): 4 drops from 40–100 mm,
# 2000 fps, σ = 20 µm; flight tracks and incline trials below.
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
# Incline examples (tools/incline_truth.h): sled mass 9.42478e-6 kg (three 1 mm zirconia spheres), sphere
# 3.14159e-6 kg, E* = 5.49061e7 Pa (zirconia 50 MPa on Al 6061).
MS=9.42478e-6
M2=1.884956e-5
MH=4.71239e-6
"$B/make_measurement" --incline angles "$D/incline_clean.csv" --seed 61 --masses $MS,$MS,$MS,$MS,$MS,$MS,$MS,$MS,$MS,$MS --noise-deg 0.1
"$B/make_measurement" --incline angles "$D/incline_friction_offset.csv" --seed 62 --mu-s 0.165 --mu-k 0.165 --masses $MH,$MH,$MH,$MH,$MH,$MH,$MH,$MH,$MH,$MH,$M2,$M2,$M2,$M2,$M2,$M2,$M2,$M2,$M2,$M2 --noise-deg 0.1
"$B/make_measurement" --incline angles "$D/incline_cohesion.csv" --seed 63 --cohesion 3e4 --e-star 5.49061e7 --masses $MH,$MH,$MH,$MH,$MH,$M2,$M2,$M2,$M2,$M2 --noise-deg 0.1
"$B/make_measurement" --incline slide "$D/incline_kinetic_friction.csv" --seed 64 --mu-k 0.14 --masses $MS --trials 6 --fps 250 --noise 1e-5
"$B/make_measurement" --incline angles "$D/incline_rolling.csv" --seed 66 --rolls 1 --mu-r 0.042 --start-deg 2 --masses 3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6,3.14159e-6 --noise-deg 0.1
