# The study's inclined-plane value (see the CSV). `sandbox diagnose` reads and validates it, but one
# mean angle cannot be split into fitted and held-out trials: the diagnosis needs per-trial angles
# (docs/diagnose.md, Kind incline) and says so.
kind: incline
scene: ../inclined_plane.yaml
data: study_inclined_plane.csv
