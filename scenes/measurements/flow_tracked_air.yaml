# "Measured" flight tracks from the tracker's end-to-end loop (docs/diagnose.md, "The tracker loop"):
# flow_launch_air.yaml run with its side camera (2000 frames/s, 640 × 480), the frames tracked by
# `sandbox track --plane-y 0` (this CSV is its tracks.csv: track,t,x,y,z, every point on y = 0, so the
# diagnosis reads two measured coordinates). Diagnosed against the vacuum baseline flow_launch.yaml.
# noise_m: the tracker's rms position error on a calibration clip with known truth (the same scene under
# gravity −4 m/s², exact parabolas; tests/test_flow_diagnosis.cpp, calibrateTrackerNoise): 3.1 µm
# (0.037 px). The estimate from third differences (1.5 µm) is too small for rendered discs, whose centroid
# error is correlated from frame to frame.
kind: flow_tracks
scene: flow_launch.yaml
data: flow_tracked_air.csv
noise_m: 3.1e-6
