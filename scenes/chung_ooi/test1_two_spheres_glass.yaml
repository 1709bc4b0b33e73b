# Chung & Ooi (2011) benchmark test 1 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"): elastic normal impact
# of two identical spheres. Case: glass (E 4.8e10 Pa, nu 0.20, rho 2800 kg/m³), R = 0.01 m, each sphere
# at 10 m/s towards the other, e = 1, mu = 0, no gravity (the test's other material, limestone, is not
# shipped).
#
# Analytic expectation: Hertz theory (Johnson 1985, §11.4, eqs. 11.23-11.24) with the relative normal
# speed V = 20 m/s, E* = 1/(2 (1-nu²)/E) = 2.5e10 Pa, R* = R/2 = 5 mm, m* = m/2 = 5.864e-3 kg:
#   delta_max = (15 m* V² / (16 E* sqrt(R*)))^(2/5)  = 274.11 µm   (physics.md: 274.1 µm)
#   F_max     = (4/3) E* sqrt(R*) delta_max^(3/2)    = 10.697 kN   (physics.md: 10.70 kN)
#   t_c       = 2.8683 (m*² / (R* E*² V))^(1/5)      = 40.340 µs   (physics.md: 40.3 µs)
# and a rebound with the same relative speed (e = 1). tests/test_chung_ooi_scenes.cpp checks the engine
# against these within 1 % (as tests/test_chung_ooi.cpp test 1).
#
# Run: build/sandbox run scenes/chung_ooi/test1_two_spheres_glass.yaml -o out/chung_ooi_test1
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOfPair, 2000 steps per contact) builds:
# dt = t_c / 2000; the centres are 2 R + 3 V dt apart, so the contact starts after three steps.
name: chung_ooi_test1_glass
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 2.0169969048445697e-08    # t_c / 2000
  duration: 5.0e-5              # 2479 steps: the 40.3 µs contact and some free flight after it
  impact_speed: 20              # relative normal speed [m/s] for the Hertz contact-time check
materials:
  glass: {youngs_modulus: 4.8e10, poisson_ratio: 0.2, density: 2800}
interactions:
  - {pair: [glass, glass], restitution: 1, friction: 0, rolling_friction: 0}
particles:
  - list:
      material: glass
      spheres:
        # z = -(R + 3 V dt / 2) and +(R + 3 V dt / 2); index 0 is the lower sphere
        - {position: [0, 0, -0.010000605099071453], radius: 0.01, velocity: [0, 0, 10], angular_velocity: [0, 0, 0]}
        - {position: [0, 0, 0.010000605099071453], radius: 0.01, velocity: [0, 0, -10], angular_velocity: [0, 0, 0]}
