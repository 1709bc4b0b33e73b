# Chung & Ooi (2011) benchmark test 7 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"): two identical spheres,
# head on, both spinning. The test is run for two materials, Al alloy and copper, each as a pair of equal
# spheres of that material (the file name lists both; there is no Al-copper pair in the test). Case
# shipped: the Al alloy pair (E 7.0e10 Pa, nu 0.30, rho 2699 kg/m³), R = 0.1 m, +/-0.2 m/s along z, both
# spinning with omega0 = 10 rad/s about +y, e = 0.5, mu = 0.4, no gravity (the test's other spins,
# 0.175...21 rad/s, and the copper pair are not shipped).
#
# Analytic expectation: rigid-body impulse theory for two spheres with Coulomb friction. The contact-point
# slip of A (below, index 0) relative to B is 2 R omega0 x; the slip closes by 7 J/m per tangential
# impulse J, so the contact slides throughout iff omega0 >= omega0* = 7 mu (1+e) v_n / (2R) = 4.2 rad/s.
# omega0 = 10 rad/s is above it, so
#   A: v_x' = -mu (1+e) v_n = -0.12 m/s;  B: v_x' = +0.12 m/s
#   both: omega' = omega0 - (5/2) mu (1+e) v_n / R = 10 - 3 = 7 rad/s (omega0 - omega' = 3 rad/s)
# tests/test_chung_ooi_scenes.cpp checks these within 1 % (test_chung_ooi.cpp test 7 checks v_x' and omega').
#
# Run: build/sandbox run scenes/chung_ooi/test7_two_spinning_spheres_al_copper.yaml -o out/chung_ooi_test7
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOfPair, 1000 steps per contact) builds:
# dt = t_c / 1000 with the elastic Hertz time at the relative speed 0.4 m/s (R* = R/2, m* = m/2),
# t_c = 731.7 µs; the centres are 2 R + 3 (0.4 m/s) dt apart, so the contact starts after three steps.
name: chung_ooi_test7_al_alloy_pair_w10
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 7.316653903002508e-07     # t_c / 1000
  duration: 1.0e-3              # 1367 steps: the contact (0.81 ms, damped) and some free flight after it
  impact_speed: 0.4             # relative normal speed
materials:
  al_alloy: {youngs_modulus: 7.0e10, poisson_ratio: 0.3, density: 2699}
interactions:
  - {pair: [al_alloy, al_alloy], restitution: 0.5, friction: 0.4, rolling_friction: 0}
particles:
  - list:
      material: al_alloy
      spheres:
        # A (index 0) below moving +z, B above moving -z; z = -/+(R + 3 (2 v_n) dt / 2)
        - {position: [0, 0, -0.10000043899923419], radius: 0.1, velocity: [0, 0, 0.2], angular_velocity: [0, 10, 0]}
        - {position: [0, 0, 0.10000043899923419], radius: 0.1, velocity: [0, 0, -0.2], angular_velocity: [0, 10, 0]}
