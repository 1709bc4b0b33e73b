# Baseline for the oblique impacts of Kharaz, Gorham & Salman (2001, Powder Technol. 120, 281–291):
# a 5 mm aluminium-oxide sphere strikes a thick soda-lime glass anvil at 3.9 m/s. Material values as the
# open verification suites use them (Lethe examples/dem/3d-oblique-wall-impact, after MFIX DEM05):
# alumina E = 380 GPa, ν = 0.23, ρ = 4000 kg/m³; glass E = 70 GPa, ν = 0.25; μ = 0.092. Restitution: the
# paper's measured normal coefficient, 0.98 (Lethe's template uses 1.0). Rolling resistance: none (the
# suites use none; a polished ceramic sphere on glass). The glass density (2500 kg/m³, soda-lime) does
# not enter: the anvil is a static plane. Hertz contact time at 3.9 m/s ≈ 13 µs: 650 steps at dt.
name: kharaz_oblique
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 2.0e-8
  duration: 1.0e-4
  impact_speed: 3.9
materials:
  alumina: {youngs_modulus: 3.8e11, poisson_ratio: 0.23, density: 4000}
  soda_lime_glass: {youngs_modulus: 7.0e10, poisson_ratio: 0.25, density: 2500}
interactions:
  - pair: [alumina, alumina]
    restitution: 0.98
    friction: 0.092
    rolling_friction: 0.0
  - pair: [alumina, soda_lime_glass]
    restitution: 0.98
    friction: 0.092
    rolling_friction: 0.0
particles:
  - list:
      material: alumina
      spheres:
        - {position: [0, 0, 0.0026], radius: 2.5e-3}
tools:
  - name: anvil
    material: soda_lime_glass
    plane: {normal: [0, 0, 1]}
    position: [0, 0, 0]
output:
  vtk_interval: 0
