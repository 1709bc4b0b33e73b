# Chung & Ooi (2011) benchmark test 6 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"): sphere on a plane at
# fixed normal speed, varying spin. Case: Al alloy sphere (E 7.0e10 Pa, nu 0.30, rho 2699 kg/m³), R = 0.1 m,
# v_n = 0.2 m/s, no tangential velocity, spin omega0 = 10 rad/s about +y, onto a rigid plane z = 0, e = 0.5,
# mu = 0.4, no gravity (the test's other spins, 0.175...21 rad/s, and nylon are not shipped). "Rigid"
# plane: E_wall = 1e4 E_sphere (same nu, rho).
#
# Analytic expectation: rigid-body impulse theory with Coulomb friction (as in test 4). The contact-point
# slip is -R omega0 x; the contact slides throughout iff omega0 >= omega0* = 3.5 mu (1+e) v_n / R = 4.2
# rad/s. omega0 = 10 rad/s is above it, so
#   v_t'  = mu (1+e) v_n                          = 0.12 m/s  (along +x)
#   omega' = omega0 - (5/2) mu (1+e) v_n / R      = 10 - 3 = 7 rad/s (omega0 - omega' = 3 rad/s)
# tests/test_chung_ooi_scenes.cpp checks v_t', omega' and omega0 - omega' within 1 % (test_chung_ooi.cpp
# test 6 checks v_t' and omega').
#
# Run: build/sandbox run scenes/chung_ooi/test6_spinning_al_alloy.yaml -o out/chung_ooi_test6
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOnPlane, 1000 steps per contact) builds:
# dt = t_c / 1000 with the elastic Hertz time t_c = 731.7 µs at v_n; the sphere starts at z = R + 3 v_n dt,
# so the contact starts after three steps.
name: chung_ooi_test6_al_alloy_w10
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 7.316946560379112e-07     # t_c / 1000
  duration: 1.0e-3              # 1367 steps: the contact (0.81 ms, damped) and some free flight after it
  impact_speed: 0.2
materials:
  al_alloy: {youngs_modulus: 7.0e10, poisson_ratio: 0.3, density: 2699}
  rigid_wall: {youngs_modulus: 7.0e14, poisson_ratio: 0.3, density: 2699}   # 1e4 E_al_alloy
interactions:
  - {pair: [al_alloy, al_alloy], restitution: 0.5, friction: 0.4, rolling_friction: 0}   # unused (one sphere)
  - {pair: [al_alloy, rigid_wall], restitution: 0.5, friction: 0.4, rolling_friction: 0}
particles:
  - list:
      material: al_alloy
      spheres:
        - {position: [0, 0, 0.10000043901679363], radius: 0.1, velocity: [0, 0, -0.2], angular_velocity: [0, 10, 0]}
tools:
  - {name: wall, material: rigid_wall, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
