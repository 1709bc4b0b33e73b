#pragma once
// The materials and interaction pairs of the study's validation setup (1 mm zirconia spheres, Al 6061-T6
// tool; μ_pt 0.154 and e_pt 0.65 measured in Riccobono et al. section 5.2), as scene YAML, for tests
// that build scenes in memory.
namespace rasp::test {

inline constexpr const char* kStudyMaterialsYaml = R"(materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.5, rolling_friction: 0.05}
  - {pair: [zirconia, al6061], restitution: 0.65, friction: 0.154, rolling_friction: 0.05}
)";

}  // namespace rasp::test
