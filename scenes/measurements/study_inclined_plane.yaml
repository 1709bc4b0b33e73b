# The study's inclined-plane value (see the CSV). `sandbox diagnose` reads and validates it; the
# incline diagnosis (friction_offset, kinetic_friction, rolling_resistance, cohesion) is not
# implemented yet and the command says so.
kind: incline
scene: ../inclined_plane.yaml
data: study_inclined_plane.csv
