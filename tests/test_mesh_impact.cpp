// Sphere–mesh contact against the analytic plane: a flat triangle mesh must act exactly like the plane
// it lies in, wherever the sphere hits it (face interior, an edge shared by two triangles, a vertex
// shared by six), including sliding across features during the contact (history hand-over).
// Reference: the analytic infinite plane of the same material (an independent code path: no mesh, no
// Bullet, no deduplication). Tolerance 0.1 % on the rebound velocity and angular velocity (issue 2).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "sandbox/core/atomic_file.h"
#include "sandbox/scene/scene.h"
#include "sandbox/engine/simulation.h"
#include "tests/study_materials.h"

namespace {

/// A flat 4 × 4 grid of 2 mm cells at z = 0, each cell split along its diagonal (normals +z). Interior
/// vertices are shared by 6 triangles, interior edges by 2.
std::string writeGridObj(const std::string& dir) {
    rasp::ensureDirectory(dir);
    std::string obj;
    const int n = 4;
    const double h = 2.0;  // mm
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            obj += "v " + std::to_string((i - n / 2) * h) + " " + std::to_string((j - n / 2) * h) + " 0\n";
    auto id = [&](int i, int j) { return std::to_string(j * (n + 1) + i + 1); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            obj += "f " + id(i, j) + " " + id(i + 1, j) + " " + id(i + 1, j + 1) + "\n";
            obj += "f " + id(i, j) + " " + id(i + 1, j + 1) + " " + id(i, j + 1) + "\n";
        }
    const std::string path = dir + "/grid.obj";
    rasp::writeFileAtomic(path, obj);
    return path;
}

std::string sceneText(const std::string& toolShape, const rasp::Vec3& x0, const rasp::Vec3& v0) {
    auto v = [](const rasp::Vec3& a) {
        char b[160];
        std::snprintf(b, sizeof b, "[%.17g, %.17g, %.17g]", a.x(), a.y(), a.z());
        return std::string(b);
    };
    return std::string(R"(
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, 0]
time: {dt: 2.0e-7, duration: 1.0}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - list:
      material: zirconia
      spheres:
        - {position: )" + v(x0) + ", radius: 5.0e-4, velocity: " + v(v0) + R"(}
tools:
  - name: surface
    material: al6061
    )" + toolShape + "\n";
}

struct Rebound {
    rasp::Vec3 v, w;
    int contactsMax = 0;
};

Rebound bounce(const std::string& yaml) {
    rasp::Scene s = rasp::parseSceneString(yaml, "build/test_out/mesh_impact/scene.yaml");
    rasp::Simulation sim(s);
    sim.prepare();
    bool touched = false;
    Rebound r;
    for (int k = 0; k < 200000; ++k) {
        sim.step();
        const auto& c = sim.world().toolContacts[0];
        r.contactsMax = std::max<int>(r.contactsMax, int(c.size()));
        if (!c.empty()) touched = true;
        if (touched && c.empty()) break;
    }
    REQUIRE(touched);
    r.v = sim.world().v[0];
    r.w = sim.world().omega[0];
    return r;
}

}  // namespace

TEST_CASE("a sphere bouncing on a flat mesh rebounds as on the analytic plane at faces, edges and vertices") {
    const std::string obj = writeGridObj("build/test_out/mesh_impact");
    const std::string mesh = "mesh: {file: " + obj.substr(obj.rfind('/') + 1) + ", units: mm}";
    const std::string plane = "plane: {normal: [0, 0, 1]}";
    const rasp::Vec3 v0(0.35, 0.2, -1.0);  // oblique: slides ≈ 25 µm over the surface during contact
    struct Case { std::string what; double x, y; };
    // Start points chosen so the contact starts at the named feature (mm, sphere 0.5 mm above z = 0 at
    // first touch; the sphere starts 0.1 mm higher and travels 0.035/0.02 mm sideways before touching).
    const Case cases[] = {
        {"face interior", 0.7e-3, -1.3e-3},
        {"grid-line edge shared by two triangles", 0.0 - 0.035e-3, 0.7e-3 - 0.02e-3},
        {"diagonal edge shared by two triangles", 0.9e-3 - 0.035e-3, 0.9e-3 - 0.02e-3},
        {"vertex shared by six triangles", 0.0 - 0.035e-3, 0.0 - 0.02e-3},
    };
    for (const Case& c : cases) {
        CAPTURE(c.what);
        const rasp::Vec3 x0(c.x, c.y, 0.5e-3 + 0.1e-3);
        const Rebound ref = bounce(sceneText(plane, x0, v0));
        const Rebound got = bounce(sceneText(mesh, x0, v0));
        CHECK(got.contactsMax == 1);  // never two contacts for one flat surface
        CHECK((got.v - ref.v).norm() <= 1e-3 * ref.v.norm());
        CHECK((got.w - ref.w).norm() <= 1e-3 * ref.w.norm());
        // The reference itself rebounded: upward, with spin from friction.
        CHECK(ref.v.z() > 0.5);
        CHECK(ref.w.norm() > 1.0);
    }
}

TEST_CASE("a sphere sliding across many triangle edges of a flat mesh feels the plane's force at every step") {
    // Same reference as above (the analytic plane). A sphere resting on the surface under gravity is
    // launched sideways at 0.2 m/s: it slides (μ = 0.154), spins up and rolls, crossing grid lines,
    // diagonals and vertices. The contact force on the mesh must equal the plane's at every step (no
    // double count, no jump when the contact moves to the next triangle): 0.1 % of the weight.
    const std::string obj = writeGridObj("build/test_out/mesh_slide");
    // Start at the static Hertz overlap δ = (m g / (4/3 E* sqrt(R)))^(2/3) so the sphere stays in contact.
    const double eStar = 1.0 / ((1 - 0.3 * 0.3) / 5.0e7 + (1 - 0.33 * 0.33) / 6.89e10);
    const double m = 6000 * 4.0 / 3.0 * 3.14159265358979 * std::pow(5e-4, 3);
    const double dStatic = std::pow(m * 9.81 / (4.0 / 3.0 * eStar * std::sqrt(5e-4)), 2.0 / 3.0);
    auto sceneFor = [&](const std::string& shape) {
        std::string y = sceneText(shape, rasp::Vec3(-3.0e-3, -2.2e-3, 0.5e-3 - dStatic), rasp::Vec3(0.2, 0.12, 0));
        const std::string g0 = "gravity: [0, 0, 0]", g1 = "gravity: [0, 0, -9.81]";
        y.replace(y.find(g0), g0.size(), g1);
        return y;
    };
    const std::string mesh = "mesh: {file: " + obj.substr(obj.rfind('/') + 1) + ", units: mm}";
    rasp::Scene sp = rasp::parseSceneString(sceneFor("plane: {normal: [0, 0, 1]}"), "build/test_out/mesh_slide/s.yaml");
    rasp::Scene sm = rasp::parseSceneString(sceneFor(mesh), "build/test_out/mesh_slide/s.yaml");
    sp.time.impactSpeed = sm.time.impactSpeed = 0.2;
    rasp::Simulation a(sp), b(sm);
    a.prepare();
    b.prepare();
    const double weight = a.world().mass[0] * 9.81;
    double worst = 0;
    int trianglesSeen = 0, lastTri = -2;
    const int steps = 100000;  // 20 ms: 4 mm of travel across the 2 mm cells
    for (int k = 0; k < steps; ++k) {
        a.step();
        b.step();
        REQUIRE(a.world().toolContacts[0].size() == 1);
        REQUIRE(b.world().toolContacts[0].size() == 1);
        worst = std::max(worst, (a.world().tools[0].force - b.world().tools[0].force).norm() / weight);
        const int tri = b.world().toolContacts[0][0].triangle;
        if (tri != lastTri) { ++trianglesSeen; lastTri = tri; }
    }
    CHECK(trianglesSeen >= 4);  // the contact really moved across triangles
    CHECK(worst <= 1e-3);
    CHECK((a.world().x[0] - b.world().x[0]).norm() <= 1e-6 * 4e-3);
}
