# The study's drop test (../drop_test.yaml) with the real Young's modulus of zirconia (Y-TZP, ≈ 200 GPa;
# the study's scene lowers it to 50 MPa as DEM practice). For comparisons with tracked trajectories the
# contact time matters: at 50 MPa a bounce at 1 m/s lasts 75 µs and delays the whole rebound flight by
# ≈ e·v·t_c ≈ 50 µm, more than a tracker's noise; at 200 GPa it lasts ≈ 4.5 µs (≈ 3 µm).
# `sandbox diagnose` resolves each contact at this dt and steps free flight at up to 1e-4 s.
extends: ../drop_test.yaml
set:
  name: drop_test_real_modulus
  materials.zirconia.youngs_modulus: 2.0e11
  time.dt: 5.0e-8
  time.impact_speed: 1.4
