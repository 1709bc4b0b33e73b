#pragma once
// The Chung & Ooi (2011) benchmark cases shared by test_chung_ooi.cpp (the test grids) and
// test_chung_ooi_scenes.cpp (scenes/chung_ooi/): materials of docs/physics.md, "Chung & Ooi benchmark data"
// and the scene builders for a sphere hitting a plane and for two equal spheres hitting head-on.
#include "tests/physics_harness.h"

namespace rasp::phys {

constexpr double kRigidFactor = 1e4;  // E_wall / E_sphere for a "rigid" plane

inline MaterialSpec rigidWallFor(const MaterialSpec& m) { return {"rigid_wall", kRigidFactor * m.E, m.nu, m.rho}; }

// Materials of Chung & Ooi (2011): docs/physics.md, "Chung & Ooi benchmark data".
const MaterialSpec kGlass{"glass", 4.8e10, 0.20, 2800};
const MaterialSpec kLimestone{"limestone", 2.0e10, 0.25, 2500};
const MaterialSpec kAlAlloy{"al_alloy", 7.0e10, 0.30, 2699};
const MaterialSpec kMgAlloy{"mg_alloy", 4.0e10, 0.35, 1800};
const MaterialSpec kAlOxide{"al_oxide", 3.8e11, 0.23, 4000};
const MaterialSpec kCastIron{"cast_iron", 1.0e11, 0.25, 7000};
const MaterialSpec kAlAlloyT4{"al_alloy", 7.0e10, 0.33, 2700};  // test 4 plane (Kharaz et al. 2001 anvil)
const MaterialSpec kSteel{"steel", 2.08e11, 0.30, 7850};
const MaterialSpec kPolyethylene{"polyethylene", 1.0e9, 0.40, 1400};
const MaterialSpec kNylon{"nylon", 2.5e9, 0.40, 1000};
const MaterialSpec kCopper{"copper", 1.2e11, 0.35, 8900};

/// One sphere of `sphere` (radius R) about to hit the plane z = 0 made of `wall` with velocity v0 and
/// spin w0; dt resolves the Hertz contact time at the normal speed with `stepsPerContact` steps, and the
/// contact starts after three steps.
inline SceneSpec planeSpec(const MaterialSpec& sphere, const MaterialSpec& wall, double e, double mu, double R,
                           const Vec3& v0, const Vec3& w0, int stepsPerContact = 1000) {
    const double vn = -v0.z();
    const HertzImpact h = hertzImpact(eStar(sphere, wall), R, sphereMass(sphere.rho, R), vn);
    SceneSpec s;
    s.dt = h.duration / stepsPerContact;
    s.impactSpeed = vn;
    s.materials = {sphere, wall};
    s.pairs = {{sphere.name, sphere.name, e, mu, 0.0}, {sphere.name, wall.name, e, mu, 0.0}};
    const double gap = 3.0 * vn * s.dt;  // contact after three steps
    s.groups = {{sphere.name, {{Vec3(0, 0, R + gap), v0, w0, R}}}};
    s.planes = {{"wall", wall.name, Vec3::UnitZ(), Vec3::Zero()}};
    return s;
}

/// Two equal spheres along z, A below moving +z at vEach, B above moving −z, both spinning at wEach.
inline SceneSpec pairSpec(const MaterialSpec& m, double e, double mu, double R, double vEach, const Vec3& wEach,
                          int stepsPerContact = 1000) {
    const double vRel = 2.0 * vEach;
    const double mass = sphereMass(m.rho, R);
    const HertzImpact h = hertzImpact(eStar(m, m), R / 2, mass / 2, vRel);
    SceneSpec s;
    s.dt = h.duration / stepsPerContact;
    s.impactSpeed = vRel;
    s.materials = {m};
    s.pairs = {{m.name, m.name, e, mu, 0.0}};
    const double gap = 3.0 * vRel * s.dt;
    s.groups = {{m.name,
                 {{Vec3(0, 0, -(R + gap / 2)), Vec3(0, 0, vEach), wEach, R},
                  {Vec3(0, 0, R + gap / 2), Vec3(0, 0, -vEach), wEach, R}}}};
    return s;
}

}  // namespace rasp::phys
