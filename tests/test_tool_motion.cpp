// Prescribed tool motion and the use of the tool's surface velocity in contacts.
#include <doctest/doctest.h>

#include <cmath>

#include "sandbox/scene/scene.h"
#include "sandbox/engine/simulation.h"
#include "sandbox/engine/tool.h"

namespace {
constexpr double kPi = 3.14159265358979323846;

rasp::Tool makeTool(const rasp::ToolDef& d) {
    rasp::Tool t;
    t.def = d;
    t.initialRotation = Eigen::AngleAxisd(d.orientationAngleDeg * kPi / 180, d.orientationAxis).toRotationMatrix();
    return t;
}
}  // namespace

TEST_CASE("tool pose follows rpm and plunge velocity, stops at the travel limit, and its surface velocity is the pose's time derivative") {
    // Reference: rigid-body kinematics. Rotation θ = 2π rpm/60 · (t − start) about an axis through a
    // point that moves with the plunge; a material point's velocity is the central finite difference of
    // its world position (step 1e-7 s, truncation error ~ (ω h)² ≈ 4e-9 relative at 2000 rpm).
    rasp::ToolDef d;
    d.name = "cutter";
    d.position = rasp::Vec3(0.01, 0.0, 0.02);
    d.rotation.enabled = true;
    d.rotation.rpm = 2000;                       // the study's cutter speed
    d.rotation.axis = rasp::Vec3(0, 1, 0);
    d.rotation.center = rasp::Vec3(0.01, 0.0, 0.02);
    d.translation.enabled = true;
    d.translation.velocity = rasp::Vec3(0, 0, -0.002);  // 2 mm/s plunge
    d.translation.maxTravel = 0.01;                     // 10 mm max (the study)
    const rasp::Tool tool = makeTool(d);
    const rasp::Vec3 local(0.02, 0.003, 0.0);  // a tooth tip 20 mm from the axis
    for (double t : {0.0123, 1.0, 4.9999}) {
        const rasp::ToolPose p = rasp::toolPoseAt(tool, t);
        const double w = 2000 * 2 * kPi / 60;
        CHECK(p.angle == doctest::Approx(w * t).epsilon(1e-12));
        CHECK(p.axisPoint.z() == doctest::Approx(0.02 - 0.002 * t).epsilon(1e-12));
        const double h = 1e-7;
        const rasp::ToolPose a = rasp::toolPoseAt(tool, t + h), b = rasp::toolPoseAt(tool, t - h);
        const rasp::Vec3 xa = a.rotation * local + a.origin, xb = b.rotation * local + b.origin;
        const rasp::Vec3 vFd = (xa - xb) / (2 * h);
        const rasp::Vec3 v = p.surfaceVelocity(p.rotation * local + p.origin);
        CHECK((v - vFd).norm() <= 1e-6 * v.norm());
        CHECK(v.norm() == doctest::Approx(w * 0.02).epsilon(1e-3));  // tip speed 4.19 m/s (docs/physics.md)
    }
    // After 5 s the plunge has reached 10 mm and stops; the rotation goes on.
    const rasp::ToolPose late = rasp::toolPoseAt(tool, 7.0);
    CHECK(late.travel == doctest::Approx(0.01));
    CHECK(late.axisPoint.z() == doctest::Approx(0.01));
    CHECK(late.velocity.norm() == 0.0);
    CHECK(late.omega.norm() > 0.0);
}

TEST_CASE("a sphere dropped at rest on a moving belt ends rolling at 2/7 of the belt speed") {
    // Reference: rigid-body mechanics with Coulomb friction. Friction is the only horizontal force, so
    // the angular momentum about the contact point stays zero: m v R − I ω = 0 ... with rolling on the belt
    // (contact-point velocity = u) this gives v = u / (1 + m R²/I) = 2u/7 for a solid sphere. It checks
    // that contacts use the tool's surface velocity. Tolerance 0.5 % (tangential compliance and the
    // finite contact stiffness leave a small oscillation).
    const char* yaml = R"(
contact_model: hertz_mindlin
gravity: [0, 0, -9.81]
time: {dt: 2.0e-6, duration: 0.1, impact_speed: 0.05}
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}
interactions:
  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.5, rolling_friction: 0.0}
  - {pair: [zirconia, al6061], restitution: 0.5, friction: 0.5, rolling_friction: 0.0}
particles:
  - list:
      material: zirconia
      spheres: [{position: [0, 0, 4.99993e-4], radius: 5.0e-4}]
tools:
  - name: belt
    material: al6061
    plane: {normal: [0, 0, 1]}
    motion:
      translation: {velocity: [0.1, 0, 0]}
)";
    rasp::Scene s = rasp::parseSceneString(yaml, "tests/belt.yaml");
    rasp::Simulation sim(s);
    sim.prepare();
    while (sim.world().step < sim.stepsTotal()) sim.step();
    const rasp::World& w = sim.world();
    const double u = 0.1, r = 5e-4;
    CHECK(w.v[0].x() == doctest::Approx(2 * u / 7).epsilon(0.005));
    // Rolling on the belt: contact-point velocity v − R ω_y equals u.
    CHECK(w.v[0].x() - r * w.omega[0].y() == doctest::Approx(u).epsilon(0.005));
    CHECK(std::abs(w.v[0].y()) < 1e-9);
}
