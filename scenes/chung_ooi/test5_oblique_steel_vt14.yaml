# Chung & Ooi (2011) benchmark test 5 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"): oblique impact at fixed
# normal speed, varying tangential speed. Case: steel sphere (E 2.08e11 Pa, nu 0.30, rho 7850 kg/m³),
# R = 1e-5 m, v_n = 5 m/s, v_t = 14 m/s onto a rigid plane z = 0, e = 1, mu = 0.3, no gravity (the test's
# other v_t, 0.1...21 m/s, and polyethylene are not shipped). "Rigid" plane: E_wall = 1e4 E_sphere.
#
# Analytic expectation: rigid-body impulse theory with Coulomb friction (as in test 4). The threshold is
# v_t* = 3.5 mu (1+e) v_n = 10.5 m/s; v_t = 14 m/s is above it, so the contact slides throughout:
#   J   = |Delta v_t| / (mu (1+e) v_n)               = 1
#   e_t = v_t'/v_t = 1 - mu (1+e) v_n / v_t          = 0.785714   (v_t' = 11 m/s)
#   omega' R = (5/2) mu (1+e) v_n                    = 7.5 m/s    (omega' = 7.5e5 rad/s about +y),
#   i.e. J_omega = 2 R omega' / (5 mu (1+e) v_n)     = 1 for a rigid body; with the engine's lever
#   c = R - delta/2 it is 1 - kappa delta_max/(2R)   = 0.99735    (kappa = 0.8176, delta_max = 64.7 nm)
# tests/test_chung_ooi_scenes.cpp checks J, J_omega and e_t within 1 % (as test_chung_ooi.cpp test 5).
#
# Run: build/sandbox run scenes/chung_ooi/test5_oblique_steel_vt14.yaml -o out/chung_ooi_test5
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOnPlane, 1000 steps per contact) builds:
# dt = t_c / 1000 with the Hertz time at v_n, t_c = 38.11 ns; the sphere starts at z = R + 3 v_n dt, so
# the contact starts after three steps.
name: chung_ooi_test5_steel_vt14
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 3.810855419365157e-11     # t_c(v_n) / 1000
  duration: 5.0e-8              # 1312 steps: the 38 ns contact and some free flight after it
  impact_speed: 5               # v_n
materials:
  steel: {youngs_modulus: 2.08e11, poisson_ratio: 0.3, density: 7850}
  rigid_wall: {youngs_modulus: 2.08e15, poisson_ratio: 0.3, density: 7850}   # 1e4 E_steel
interactions:
  - {pair: [steel, steel], restitution: 1, friction: 0.3, rolling_friction: 0}   # unused (one sphere)
  - {pair: [steel, rigid_wall], restitution: 1, friction: 0.3, rolling_friction: 0}
particles:
  - list:
      material: steel
      spheres:
        - {position: [0, 0, 1.0000571628312905e-05], radius: 1.0e-5, velocity: [14, 0, -5], angular_velocity: [0, 0, 0]}
tools:
  - {name: wall, material: rigid_wall, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
