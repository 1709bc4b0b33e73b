# Chung & Ooi (2011) benchmark test 2 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"): elastic normal impact
# of a sphere on a rigid plane. Case: Al alloy sphere (E 7.0e10 Pa, nu 0.30, rho 2699 kg/m³), R = 0.1 m,
# 0.2 m/s onto the plane z = 0, e = 1, mu = 0, no gravity (the test's other material, Mg alloy, is not
# shipped). "Rigid" plane: a wall material with E = 1e4 E_sphere (same nu, rho), so E* is within 1e-4 of
# E/(1-nu²), the rigid-plane value behind physics.md's numbers.
#
# Analytic expectation: Hertz theory (Johnson 1985, §11.4) with R* = R, m* = m = 11.306 kg, V = 0.2 m/s,
# E* = 1/((1-nu²)/E + (1-nu²)/(1e4 E)) = 7.6915e10 Pa:
#   delta_max = (15 m* V² / (16 E* sqrt(R*)))^(2/5)  = 49.719 µm   (physics.md: 49.7 µm)
#   F_max     = (4/3) E* sqrt(R*) delta_max^(3/2)    = 11.369 kN   (physics.md: 11.37 kN)
#   t_c       = 2.8683 (m*² / (R* E*² V))^(1/5)      = 731.69 µs   (physics.md: 732 µs)
# tests/test_chung_ooi_scenes.cpp checks the engine against these within 1 % (as test_chung_ooi.cpp test 2).
#
# Run: build/sandbox run scenes/chung_ooi/test2_sphere_plane_al_alloy.yaml -o out/chung_ooi_test2
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOnPlane, 2000 steps per contact) builds:
# dt = t_c / 2000; the sphere starts at z = R + 3 V dt, so the contact starts after three steps.
name: chung_ooi_test2_al_alloy
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 3.658473280189556e-07     # t_c / 2000
  duration: 1.0e-3              # 2733 steps: the 732 µs contact and some free flight after it
  impact_speed: 0.2
materials:
  al_alloy: {youngs_modulus: 7.0e10, poisson_ratio: 0.3, density: 2699}
  rigid_wall: {youngs_modulus: 7.0e14, poisson_ratio: 0.3, density: 2699}   # 1e4 E_al_alloy
interactions:
  - {pair: [al_alloy, al_alloy], restitution: 1, friction: 0, rolling_friction: 0}   # unused (one sphere)
  - {pair: [al_alloy, rigid_wall], restitution: 1, friction: 0, rolling_friction: 0}
particles:
  - list:
      material: al_alloy
      spheres:
        - {position: [0, 0, 0.10000021950839681], radius: 0.1, velocity: [0, 0, -0.2], angular_velocity: [0, 0, 0]}
tools:
  - {name: wall, material: rigid_wall, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
