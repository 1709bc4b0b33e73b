# Chung & Ooi (2011) benchmark test 4 (Granular Matter 13:643-656;
# docs/physics.md, "Chung & Ooi benchmark data"; after Kharaz, Gorham &
# Salman 2001): oblique impact at fixed speed. Case: Al oxide sphere (E 3.8e11 Pa, nu 0.23, rho 4000
# kg/m³), R = 2.5 mm, |v| = 3.9 m/s at theta = 45° from the normal onto an Al alloy plane with its real
# properties (E 7.0e10 Pa, nu 0.33, rho 2700 kg/m³: not a rigid wall), e = 0.98, mu = 0.092, no gravity
# (the test's other angles, 5°...85°, are not shipped). v = (v sin theta, 0, -v cos theta):
# v_t = v_n = 2.7577 m/s (the two differ in the last digit: sin and cos of 45° rounded in double).
#
# Analytic expectation: rigid-body impulse theory with Coulomb friction (Maw, Barber & Fawcett 1976;
# Wu, Thornton & Li 2003). tan theta = 1 >= 3.5 mu (1+e) = 0.6376 (theta* = 32.52°), so the contact slides
# throughout and
#   e_t = v_t'/v_t = 1 - mu (1+e) cot theta                     = 0.81784
#   omega' = (5/2) mu (1+e) v cos theta / R                     = 502.35 rad/s, about +y (the rolling
#            sense here; physics.md writes it with a minus sign in its convention)
#   contact-point rebound angle atan((tan theta - 3.5 mu (1+e))/e) = 20.296°
#   centre-of-mass rebound angle atan((tan theta - mu (1+e))/e)    = 39.846°
# Finite overlap: the lever is c = R - delta/2 (docs/physics.md, "Hertz–Mindlin equations"): omega' is the rigid-body
# value times (1 - kappa delta_max/(2R)) = 0.99793, kappa = 0.8176 (force-weighted mean overlap of a Hertz
# impact, tests/physics_harness.h kHertzMeanOverlapFraction), delta_max = 12.64 µm (Hertz at v_n): omega'
# = 501.31 rad/s, contact-point rebound angle 20.345°. tests/test_chung_ooi_scenes.cpp checks these within
# 1 % (as test_chung_ooi.cpp test 4).
#
# Run: build/sandbox run scenes/chung_ooi/test4_oblique_al_oxide_45deg.yaml -o out/chung_ooi_test4
#
# The numbers are the ones tests/test_chung_ooi.cpp (impactOnPlane, 1000 steps per contact) builds:
# dt = t_c / 1000 with the Hertz time at v_n, t_c = 13.49 µs; the sphere starts at z = R + 3 v_n dt, so the
# contact starts after three steps.
name: chung_ooi_test4_al_oxide_45deg
contact_model: hertz_mindlin
gravity: [0, 0, 0]
time:
  dt: 1.349295250071831e-08     # t_c(v_n) / 1000
  duration: 2.0e-5              # 1482 steps: the 13.5 µs contact and some free flight after it
  impact_speed: 2.7577164466275357   # v_n
materials:
  al_oxide: {youngs_modulus: 3.8e11, poisson_ratio: 0.23, density: 4000}
  al_alloy: {youngs_modulus: 7.0e10, poisson_ratio: 0.33, density: 2700}   # the anvil of Kharaz et al.
interactions:
  - {pair: [al_oxide, al_oxide], restitution: 0.98, friction: 0.092, rolling_friction: 0}   # unused (one sphere)
  - {pair: [al_oxide, al_alloy], restitution: 0.98, friction: 0.092, rolling_friction: 0}
particles:
  - list:
      material: al_oxide
      spheres:
        - {position: [0, 0, 0.0025001116292110745], radius: 0.0025, velocity: [2.7577164466275352, 0, -2.7577164466275357], angular_velocity: [0, 0, 0]}
tools:
  - {name: wall, material: al_alloy, plane: {normal: [0, 0, 1]}, position: [0, 0, 0]}
