# Chung & Ooi (2011) benchmark test 3 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"): normal impact with
# damping on a rigid plane. Case: Al oxide sphere (E 3.8e11 Pa, nu 0.23, rho 4000 kg/m³), R = 2.5 mm,
# 3.9 m/s onto the plane z = 0, e = 0.6, mu = 0, no gravity (the test's other inputs, e = 0.2/0.4/0.8/1.0,
# 0.5 m/s and cast iron, are not shipped). "Rigid" plane: E_wall = 1e4 E_sphere (same nu, rho).
#
# Analytic expectation: the definition of the coefficient of restitution, e = v'_n / v_n, with the
# input as the target: the sphere leaves at v'_n = e v_n = 0.6 x 3.9 = 2.34 m/s, independently of the
# speed for the Hertzian damping gamma_n ∝ delta^(1/4) (Tsuji et al. 1992; Thornton et al. 2013, Powder
# Technol. 233:30). tests/test_chung_ooi_scenes.cpp checks e within 0.5 % (as test_chung_ooi.cpp test 3).
#
# Run: build/sandbox run scenes/chung_ooi/test3_damped_impact_al_oxide.yaml -o out/chung_ooi_test3
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOnPlane, 1000 steps per contact) builds:
# dt = t_c / 1000 with the elastic Hertz time t_c = 2.8683 (m² / (R E*² V))^(1/5) = 6.105 µs; the sphere
# starts at z = R + 3 V dt, so the contact starts after three steps.
name: chung_ooi_test3_al_oxide_e06
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 6.104827084664021e-09     # t_c / 1000
  duration: 8.0e-6              # 1310 steps: the contact (6.5 µs, damped) and some free flight after it
  impact_speed: 3.9
materials:
  al_oxide: {youngs_modulus: 3.8e11, poisson_ratio: 0.23, density: 4000}
  rigid_wall: {youngs_modulus: 3.8e15, poisson_ratio: 0.23, density: 4000}   # 1e4 E_al_oxide
interactions:
  - {pair: [al_oxide, al_oxide], restitution: 0.6, friction: 0, rolling_friction: 0}   # unused (one sphere)
  - {pair: [al_oxide, rigid_wall], restitution: 0.6, friction: 0, rolling_friction: 0}
particles:
  - list:
      material: al_oxide
      spheres:
        - {position: [0, 0, 0.0025000714264768907], radius: 0.0025, velocity: [0, 0, -3.9], angular_velocity: [0, 0, 0]}
tools:
  - {name: wall, material: rigid_wall, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
