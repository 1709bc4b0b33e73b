// Parametric rasp cutter, collection cup and guide (sandbox/geometry/cutter_generator.h, sandbox/geometry/part_generator.h).
// The checks look at the meshes with their own tools (winding numbers, connected components, Euler
// characteristic, face normals at identified features), not at the generator's loops, and compare them
// with closed-form geometry. Every tolerance says where it comes from.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/geometry/cutter_generator.h"
#include "sandbox/core/errors.h"
#include "sandbox/geometry/mesh_import.h"
#include "sandbox/geometry/part_generator.h"
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/core/yaml_reader.h"

using namespace rasp;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// --- independent mesh analysis ------------------------------------------------------------------------

/// Generalised winding number of a closed mesh about p: Σ solid angles / 4π, with the solid angle of a
/// triangle from Van Oosterom & Strackee (1983), tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (b·c)|a| +
/// (c·a)|b|). ≈ 1 inside an outward-oriented closed surface, ≈ 0 outside.
double windingNumber(const TriMesh& m, const Vec3& p) {
    double sum = 0;
    for (const auto& t : m.triangles) {
        const Vec3 a = m.vertices[t[0]] - p, b = m.vertices[t[1]] - p, c = m.vertices[t[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double num = a.dot(b.cross(c));
        const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        sum += 2.0 * std::atan2(num, den);
    }
    return sum / (4.0 * kPi);
}

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
    void unite(int a, int b) { parent[find(a)] = find(b); }
};

/// Number of connected pieces of the surface (triangles sharing a vertex).
int surfaceComponents(const TriMesh& m) {
    UnionFind uf(m.vertices.size());
    std::vector<char> used(m.vertices.size(), 0);
    for (const auto& t : m.triangles) {
        uf.unite(t[0], t[1]);
        uf.unite(t[1], t[2]);
        for (int k = 0; k < 3; ++k) used[t[k]] = 1;
    }
    std::set<int> roots;
    for (size_t i = 0; i < m.vertices.size(); ++i)
        if (used[i]) roots.insert(uf.find(static_cast<int>(i)));
    return static_cast<int>(roots.size());
}

/// V − E + F over the referenced vertices; for a closed 2-manifold of c components and total genus g it
/// is 2c − 2g.
int eulerCharacteristic(const TriMesh& m) {
    std::set<std::pair<int, int>> edges;
    std::set<int> verts;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = t[k], b = t[(k + 1) % 3];
            edges.insert({std::min(a, b), std::max(a, b)});
            verts.insert(a);
        }
    return static_cast<int>(verts.size()) - static_cast<int>(edges.size()) + static_cast<int>(m.triangles.size());
}

double radiusXY(const Vec3& v) { return std::hypot(v.x(), v.y()); }

/// A tooth found in the mesh: the vertices farther from the axis than `rCut`, grouped by mesh edges.
struct FoundTooth {
    int tipVertex = -1;  ///< the vertex of the group farthest from the axis
    double angle = 0;    ///< polar angle of that vertex [rad]
    double z = 0;        ///< mean z of the group [m]
};

std::vector<FoundTooth> findTeeth(const TriMesh& m, double rCut) {
    UnionFind uf(m.vertices.size());
    auto high = [&](int i) { return radiusXY(m.vertices[i]) > rCut; };
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k)
            if (high(t[k]) && high(t[(k + 1) % 3])) uf.unite(t[k], t[(k + 1) % 3]);
    std::map<int, std::vector<int>> groups;
    for (size_t i = 0; i < m.vertices.size(); ++i)
        if (high(static_cast<int>(i))) groups[uf.find(static_cast<int>(i))].push_back(static_cast<int>(i));
    std::vector<FoundTooth> out;
    for (const auto& [root, members] : groups) {
        FoundTooth t;
        double zSum = 0;
        for (int i : members) {
            zSum += m.vertices[i].z();
            if (t.tipVertex < 0 || radiusXY(m.vertices[i]) > radiusXY(m.vertices[t.tipVertex])) t.tipVertex = i;
        }
        t.z = zSum / members.size();
        t.angle = std::atan2(m.vertices[t.tipVertex].y(), m.vertices[t.tipVertex].x());
        out.push_back(t);
    }
    return out;
}

double rootRadiusMm(const CutterSpec& s) { return 0.5 * s.outer_diameter_mm - s.tooth_height_mm; }

/// Signed distance between angles, wrapped into (−π, π].
double wrapPi(double a) {
    a = std::fmod(a, 2 * kPi);
    if (a <= -kPi) a += 2 * kPi;
    if (a > kPi) a -= 2 * kPi;
    return a;
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("rasp_test_cutter_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
}

CutterSpec withTeeth(int n) {
    CutterSpec s;
    s.teeth_per_row = n;
    return s;
}

/// The facet bound of cutterVolumeFormula (header): a polygon inscribed in a circle with angular steps
/// ≤ Δ misses at most Δ²/6 of the area; for the logarithmic back spiral r = R e^{kψ} the same expansion
/// gives Δ²(1 + k²)/6 of its sector area. The root ring's samples are ≤ 1.2·2π/segments apart (header).
double cutterFacetBound(const CutterSpec& s) {
    const double d = 1.2 * 2 * kPi / s.segments;
    const double rT = 0.5 * s.outer_diameter_mm * 1e-3, rR = rootRadiusMm(s) * 1e-3, rB = 0.5 * s.hub_diameter_mm * 1e-3;
    const double k = std::tan(s.clearance_angle_deg * kDeg);
    const double spiralSector = (rT * rT - rR * rR) / (4 * k);
    const double curved = kPi * (rR * rR + rB * rB) * s.width_mm * 1e-3 +
                          (1 + k * k) * s.rows * s.teeth_per_row * spiralSector * s.tooth_width_mm * 1e-3;
    return d * d / 6.0 * curved;
}

}  // namespace

// --- cutter: topology and orientation ---------------------------------------------------------------------

TEST_CASE("cutter generator: default cutter is one watertight closed surface with outward normals") {
    const CutterSpec s;
    const TriMesh m = generateCutter(s);
    REQUIRE(m.isValid());
    CHECK(m.isWatertight());
    CHECK(m.volume() > 0);
    CHECK(surfaceComponents(m) == 1);
    // A ring with a bore is a solid torus: genus 1, so χ = 0. Without the bore it is a ball, χ = 2.
    CHECK(eulerCharacteristic(m) == 0);
    CutterSpec solid;
    solid.hub_diameter_mm = 0;
    const TriMesh ms = generateCutter(solid);
    CHECK(ms.isWatertight());
    CHECK(eulerCharacteristic(ms) == 2);

    // Outward: a point just outside each face (along its normal) has winding number 0, a point just inside
    // has 1. ε = 1 µm is far below the smallest feature (a facet of ≈ 1 mm), far above rounding.
    const double eps = 1e-6;
    int bad = 0, tested = 0;
    for (int i = 0; i < static_cast<int>(m.triangles.size()); i += 3) {
        const auto& t = m.triangles[i];
        const Vec3 c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
        const Vec3 n = m.faceNormal(i);
        const double wOut = windingNumber(m, c + eps * n), wIn = windingNumber(m, c - eps * n);
        if (std::abs(wOut) > 1e-3 || std::abs(wIn - 1) > 1e-3) ++bad;
        ++tested;
    }
    CHECK(tested > 1000);
    CHECK(bad == 0);

    // Normals of the cylindrical and flat surfaces, identified by where their vertices lie.
    const double rRoot = rootRadiusMm(s) * 1e-3, rBore = 0.5 * s.hub_diameter_mm * 1e-3, hw = 0.5 * s.width_mm * 1e-3;
    const double rTip = cutterTipRadius(s);
    int root = 0, bore = 0, caps = 0, teeth = 0;
    for (int i = 0; i < static_cast<int>(m.triangles.size()); ++i) {
        const auto& t = m.triangles[i];
        const Vec3 n = m.faceNormal(i);
        const Vec3 c = (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
        const Vec3 radial = Vec3(c.x(), c.y(), 0).normalized();
        int outermost = t[0];
        for (int k = 1; k < 3; ++k)
            if (radiusXY(m.vertices[t[k]]) > radiusXY(m.vertices[outermost])) outermost = t[k];
        const Vec3 radialOut = Vec3(m.vertices[outermost].x(), m.vertices[outermost].y(), 0).normalized();
        bool onRoot = true, onBore = true, onTop = true, onBottom = true, aboveRoot = false;
        for (int k = 0; k < 3; ++k) {
            const Vec3& v = m.vertices[t[k]];
            onRoot = onRoot && std::abs(radiusXY(v) - rRoot) < 1e-12;
            onBore = onBore && std::abs(radiusXY(v) - rBore) < 1e-12;
            onTop = onTop && std::abs(v.z() - hw) < 1e-15;
            onBottom = onBottom && std::abs(v.z() + hw) < 1e-15;
            aboveRoot = aboveRoot || radiusXY(v) > rRoot + 1e-9;
        }
        const bool side = std::abs(n.z()) < 1e-9;
        if (side && onRoot) {  // facets of the root polygon face away from the axis: n·r̂ ≥ cos(Δ/2)
            ++root;
            CHECK(n.dot(radial) > 0.99);
        } else if (side && onBore) {  // the bore's facets face the axis
            ++bore;
            CHECK(n.dot(radial) < -0.99);
        } else if (onTop || onBottom) {
            ++caps;
            CHECK(n.z() == doctest::Approx(onTop ? 1.0 : -1.0).epsilon(1e-12));
        } else if (side && aboveRoot) {
            // Outer tooth faces, against the radial direction at their outermost vertex: the back spiral
            // faces outwards; the rake face is the only one that may face slightly inwards, by exactly
            // sin(rake) at the tip: n·r̂ = −sin γ.
            ++teeth;
            CHECK(n.dot(radialOut) > -std::sin(s.rake_angle_deg * kDeg) - 1e-9);
        }
    }
    CHECK(root > 0);
    CHECK(bore == 2 * s.segments);
    CHECK(caps > 0);
    CHECK(teeth > 0);
    CHECK(rTip > rRoot);
}

TEST_CASE("cutter generator: the mesh has rows times teeth_per_row separate teeth reaching the tip radius") {
    std::vector<CutterSpec> specs = {CutterSpec{}, withTeeth(8), withTeeth(5)};
    specs.back().rows = 1;
    CutterSpec wide;
    wide.width_mm = 20;
    wide.rows = 4;
    wide.teeth_per_row = 10;
    specs.push_back(wide);
    for (const CutterSpec& s : specs) {
        CAPTURE(s.rows);
        CAPTURE(s.teeth_per_row);
        const TriMesh m = generateCutter(s);
        CHECK(m.isWatertight());
        // Vertices above mid tooth height, joined by mesh edges: one group per tooth.
        const std::vector<FoundTooth> found = findTeeth(m, (rootRadiusMm(s) + 0.5 * s.tooth_height_mm) * 1e-3);
        CHECK(found.size() == static_cast<size_t>(s.rows * s.teeth_per_row));
        for (const FoundTooth& t : found)
            CHECK(radiusXY(m.vertices[t.tipVertex]) == doctest::Approx(cutterTipRadius(s)).epsilon(1e-12));
    }
}

TEST_CASE("cutter generator: random valid cutter specs all give watertight meshes within the facet bound") {
    // Random specs over wide ranges; the invalid ones must be rejected with InputError, the valid ones must
    // give closed meshes whose volume is the formula's within the facet bound. (While writing the
    // generator this ran with 20 000 specs, 5 060 of them valid, and with winding-number orientation
    // checks of every cap face on 6 000 more, 1 533 valid: no failure.)
    std::mt19937 rng(20240611);
    auto u = [&rng]() { return static_cast<double>(rng()) / 4294967296.0; };  // [0, 1), portable
    int valid = 0;
    for (int it = 0; it < 400; ++it) {
        CutterSpec s;
        s.outer_diameter_mm = 10 + 60 * u();
        s.width_mm = 2 + 30 * u();
        s.hub_diameter_mm = u() < 0.2 ? 0 : 0.6 * s.outer_diameter_mm * u();
        s.tooth_height_mm = 0.1 + 0.3 * s.outer_diameter_mm * u();
        s.rows = 1 + static_cast<int>(6 * u());
        s.teeth_per_row = 1 + static_cast<int>(40 * u());
        s.tooth_width_mm = s.width_mm / s.rows * u();
        s.rake_angle_deg = -44 + 88 * u();
        s.clearance_angle_deg = 0.5 + 59 * u();
        s.stagger_deg = u() < 0.2 ? 360.0 / s.teeth_per_row * static_cast<int>(3 * u()) : -360 + 720 * u();
        s.segments = 8 + static_cast<int>(300 * u());
        TriMesh m;
        try {
            m = generateCutter(s);
        } catch (const InputError&) {
            continue;
        }
        ++valid;
        CAPTURE(it);
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - cutterVolumeFormula(s)) <= cutterFacetBound(s));
    }
    CHECK(valid > 50);
}

// --- cutter: sizes ----------------------------------------------------------------------------------------

TEST_CASE("cutter generator: cutter volume equals the analytic formula within the facet bound") {
    // The formula is for the ideal curved cutter; the mesh is inscribed in the root circle, the spiral and
    // (from inside) the bore, so it differs by at most the facet bound, which falls as 1/segments².
    std::vector<double> error;
    for (int segments : {96, 768}) {
        CutterSpec s;
        s.segments = segments;
        const TriMesh m = generateCutter(s);
        const double v = m.volume(), formula = cutterVolumeFormula(s), bound = cutterFacetBound(s);
        CAPTURE(segments);
        CAPTURE(v);
        CAPTURE(formula);
        CAPTURE(bound / formula);
        CHECK(std::abs(v - formula) <= bound);
        error.push_back(std::abs(v - formula));
    }
    // 8× the segments: the error must shrink like 1/segments² (64×); allow for the tooth base samples,
    // whose share of the root ring changes with the segment count.
    CHECK(error[1] < error[0] / 30);
    // The bound at 96 segments is the 1.8e-3 stated in the header.
    CHECK(cutterFacetBound(CutterSpec{}) / cutterVolumeFormula(CutterSpec{}) < 1.8e-3);
    for (const CutterSpec& s : {withTeeth(8), withTeeth(1)}) {
        CHECK(std::abs(generateCutter(s).volume() - cutterVolumeFormula(s)) <= cutterFacetBound(s));
    }
}

TEST_CASE("cutter generator: tooth profile area formula equals the mesh volume added per unit tooth width") {
    // Widening every tooth by Δw adds rows·teeth·A_mesh·Δw to the mesh volume, where A_mesh is the mesh's
    // tooth cross-section above the root POLYGON. It differs from the formula's area above the root CIRCLE
    // by the arc segments under the tooth (≤ R_root² Δ² footprint / 12) and the spiral chords
    // (≤ Δ²(1 + k²)/6 of the spiral sector); at 1024 segments both are below 1e-5 of A.
    CutterSpec a, b;
    a.segments = b.segments = 1024;
    a.tooth_width_mm = 2.0;
    b.tooth_width_mm = 3.0;
    const double dV = generateCutter(b).volume() - generateCutter(a).volume();
    const double areaFromMesh = dV / (a.rows * a.teeth_per_row * 1e-3);
    const double area = cutterToothProfileArea(a);
    const double d = 1.2 * 2 * kPi / a.segments, k = std::tan(a.clearance_angle_deg * kDeg);
    const double rT = 22e-3, rR = 19e-3;
    const double bound = rR * rR * d * d * (60 * kDeg) / 12 + d * d * (1 + k * k) / 6 * (rT * rT - rR * rR) / (4 * k);
    CAPTURE(area);
    CAPTURE(areaFromMesh);
    CHECK(std::abs(areaFromMesh - area) <= bound + 1e-6 * area);  // + rounding of a volume difference
    // The default tooth is ≈ 11 mm² (docs/cutter-geometry.md): a 7 mm long, 3 mm high sawtooth.
    CHECK(area * 1e6 == doctest::Approx(11.0).epsilon(0.01));
}

TEST_CASE("cutter generator: cutter bounding box spans the width along z and the tip circle in x and y") {
    for (const CutterSpec& s : {CutterSpec{}, withTeeth(8)}) {
        const TriMesh m = generateCutter(s);
        const Aabb box = m.bounds();
        const double rTip = cutterTipRadius(s), hw = 0.5 * s.width_mm * 1e-3;
        CHECK(box.lo.z() == doctest::Approx(-hw).epsilon(1e-14));
        CHECK(box.hi.z() == doctest::Approx(hw).epsilon(1e-14));
        double rMax = 0, rMin = 1e300;
        for (const Vec3& v : m.vertices) {
            rMax = std::max(rMax, radiusXY(v));
            rMin = std::min(rMin, radiusXY(v));
        }
        CHECK(rMax == doctest::Approx(rTip).epsilon(1e-12));  // tip vertices lie on the tip circle
        CHECK(rMin == doctest::Approx(0.5 * s.hub_diameter_mm * 1e-3).epsilon(1e-12));
        // In x and y the box reaches the tip circle up to the angular spacing of the tips: some tip lies
        // within half a pitch of every axis direction.
        const double lo = rTip * std::cos(kPi / s.teeth_per_row);
        for (int k = 0; k < 2; ++k) {
            CHECK(box.hi[k] <= rTip * (1 + 1e-12));
            CHECK(-box.lo[k] <= rTip * (1 + 1e-12));
            CHECK(box.hi[k] >= lo);
            CHECK(-box.lo[k] >= lo);
        }
    }
}

// --- cutter: tooth orientation and stagger ----------------------------------------------------------------

TEST_CASE("cutter generator: teeth face positive rotation about plus z with the specified rake and clearance angles") {
    for (double rake : {10.0, -10.0, 0.0}) {
        CutterSpec s;
        s.rake_angle_deg = rake;
        s.segments = 2048;  // fine spiral steps, so that the first back facet follows the spiral's tangent
        CAPTURE(rake);
        const TriMesh m = generateCutter(s);
        const double rRoot = rootRadiusMm(s) * 1e-3;
        const std::vector<FoundTooth> teeth = findTeeth(m, (rootRadiusMm(s) + 0.5 * s.tooth_height_mm) * 1e-3);
        REQUIRE(teeth.size() == static_cast<size_t>(s.rows * s.teeth_per_row));
        int rakeFaces = 0, backFaces = 0;
        for (const FoundTooth& tooth : teeth) {
            const Vec3& T = m.vertices[tooth.tipVertex];
            const Vec3 r = Vec3(T.x(), T.y(), 0).normalized();
            const Vec3 motion = Vec3::UnitZ().cross(r);  // velocity direction of the tip for ω along +z
            for (int i = 0; i < static_cast<int>(m.triangles.size()); ++i) {
                const auto& t = m.triangles[i];
                if (t[0] != tooth.tipVertex && t[1] != tooth.tipVertex && t[2] != tooth.tipVertex) continue;
                const Vec3 n = m.faceNormal(i);
                if (std::abs(n.z()) > 1e-9) continue;  // side caps of the tooth
                bool touchesRoot = false;
                for (int k = 0; k < 3; ++k) touchesRoot = touchesRoot || std::abs(radiusXY(m.vertices[t[k]]) - rRoot) < 1e-12;
                // The rake face is the straight face from the tip down to the root circle; the back face
                // reaches the root only after several facets.
                if (touchesRoot) {
                    ++rakeFaces;
                    CHECK(n.dot(motion) > 0.7);  // faces the direction of motion
                    CHECK(std::atan2(-n.dot(r), n.dot(motion)) / kDeg == doctest::Approx(rake).epsilon(1e-9).scale(1));
                } else {
                    ++backFaces;
                    CHECK(n.dot(motion) < 0);  // faces backwards
                    CHECK(std::abs(std::atan2(-n.dot(motion), n.dot(r)) / kDeg - s.clearance_angle_deg) < 0.2);
                }
            }
        }
        CHECK(rakeFaces >= static_cast<int>(teeth.size()));
        CHECK(backFaces >= static_cast<int>(teeth.size()));
    }
}

TEST_CASE("cutter generator: each cutter row is turned by stagger_deg relative to the previous one") {
    for (double stagger : {15.0, -7.5, 30.0, 0.0}) {
        CutterSpec s;
        s.stagger_deg = stagger;  // 30° and 0° make the base angles of all rows coincide
        CAPTURE(stagger);
        const TriMesh m = generateCutter(s);
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - cutterVolumeFormula(s)) <= cutterFacetBound(s));
        std::vector<FoundTooth> teeth = findTeeth(m, (rootRadiusMm(s) + 0.5 * s.tooth_height_mm) * 1e-3);
        REQUIRE(teeth.size() == static_cast<size_t>(s.rows * s.teeth_per_row));
        // Rows by axial position, lowest z first (row 0 at z = −W/2).
        std::set<double> zs;
        for (const FoundTooth& t : teeth) zs.insert(std::round(t.z * 1e6) / 1e6);
        REQUIRE(zs.size() == static_cast<size_t>(s.rows));
        const std::vector<double> rowZ(zs.begin(), zs.end());
        const double pitch = 2 * kPi / s.teeth_per_row;
        for (const FoundTooth& t : teeth) {
            const int row = static_cast<int>(std::find(rowZ.begin(), rowZ.end(), std::round(t.z * 1e6) / 1e6) - rowZ.begin());
            // Tip angle of tooth j in row k: k·stagger + j·pitch.
            const double offset = wrapPi(t.angle - row * stagger * kDeg);
            const double j = offset / pitch;
            CHECK(std::abs(j - std::round(j)) * pitch < 1e-9);
        }
    }
}

// --- input errors --------------------------------------------------------------------------------------------

TEST_CASE("cutter generator: bad cutter specs give InputError naming the key") {
    struct Case {
        const char* yaml;
        const char* key;
    };
    const Case cases[] = {
        {"outer_diameter_mm: -5\n", "outer_diameter_mm"},
        {"rows: 4\ntooth_width_mm: 3\n", "tooth_width_mm"},  // 4 · 3 = 12 leaves no plain band
        {"tooth_height_mm: 9\n", "tooth_height_mm"},         // thicker than the 9 mm wall 13 − 4
        {"hub_diameter_mm: 40\n", "hub_diameter_mm"},        // located at the only key the file sets
        {"teeth_per_row: 20\n", "teeth_per_row"},            // 20 · 23.1° > 360°
        {"rake_angle_deg: 50\n", "rake_angle_deg"},
        {"clearance_angle_deg: 45\nrake_angle_deg: 40\n", "clearance_angle_deg"},  // wedge 5°
        {"teeth_per_rwo: 8\n", "did you mean 'teeth_per_row'"},
        {"segments: 4\n", "segments"},
        {"rows: 2.5\n", "rows"},
        {"type: cup\n", "type"},
        {"width_mm: .nan\n", "width_mm"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.yaml);
        const YamlDocument doc = YamlDocument::fromString(c.yaml, "specs/x.yaml");
        std::string message;
        try {
            parseCutterSpec(doc.root());
        } catch (const InputError& e) {
            message = e.what();
        }
        CAPTURE(message);
        CHECK(message.find(c.key) != std::string::npos);
        CHECK(message.find("specs/x.yaml:") != std::string::npos);
    }
    // Specs built in code are validated by the generator and the formulas.
    CutterSpec s;
    s.rows = 0;
    CHECK_THROWS_WITH_AS(generateCutter(s), doctest::Contains("rows"), InputError);
    s = CutterSpec{};
    s.teeth_per_row = 30;
    CHECK_THROWS_WITH_AS(generateCutter(s), doctest::Contains("teeth_per_row"), InputError);
    CHECK_THROWS_WITH_AS(cutterVolumeFormula(s), doctest::Contains("teeth_per_row"), InputError);
    s = CutterSpec{};
    s.clearance_angle_deg = 0;
    CHECK_THROWS_WITH_AS(cutterToothProfileArea(s), doctest::Contains("clearance_angle_deg"), InputError);
}

TEST_CASE("cutter generator: bad cup and guide specs give InputError naming the key") {
    struct Case {
        const char* yaml;
        const char* key;
    };
    const Case cases[] = {
        {"type: cup\ninlet_size_mm: [70, 10]\n", "inlet_size_mm"},  // wider than the 60 mm cavity
        {"type: cup\ninner_size_mm: [60, 30]\n", "inner_size_mm"},
        {"type: cup\nwall_mm: 0\n", "wall_mm"},
        {"type: cup\nwal_mm: 2\n", "did you mean 'wall_mm'"},
        {"type: guide\ntop_gap_mm: 200\n", "top_gap_mm"},  // plates at 81° from vertical
        {"type: guide\nthickness_mm: -1\n", "thickness_mm"},
        {"type: gide\n", "did you mean 'guide'"},
        {"length_mm: 3\n", "type"},  // generatePart needs the type
    };
    for (const Case& c : cases) {
        CAPTURE(c.yaml);
        const YamlDocument doc = YamlDocument::fromString(c.yaml, "specs/p.yaml");
        std::string message;
        try {
            generatePart(doc.root());
        } catch (const InputError& e) {
            message = e.what();
        }
        CAPTURE(message);
        CHECK(message.find(c.key) != std::string::npos);
        CHECK(message.find("specs/p.yaml:") != std::string::npos);
    }
    CupSpec cup;
    cup.wall_mm = -1;
    CHECK_THROWS_WITH_AS(generateCup(cup), doctest::Contains("wall_mm"), InputError);
    GuideSpec guide;
    guide.bottom_gap_mm = 0;
    CHECK_THROWS_WITH_AS(generateGuide(guide), doctest::Contains("bottom_gap_mm"), InputError);
}

TEST_CASE("cutter generator: parseCutterSpec reads every key and keeps the defaults of absent ones") {
    const YamlDocument all = YamlDocument::fromString(
        "type: cutter\nouter_diameter_mm: 50\nwidth_mm: 16\nhub_diameter_mm: 10\ntooth_height_mm: 2.5\nrows: 2\n"
        "teeth_per_row: 9\ntooth_width_mm: 4\nrake_angle_deg: -5\nclearance_angle_deg: 25\nstagger_deg: 20\n"
        "segments: 120\n",
        "specs/all.yaml");
    const CutterSpec s = parseCutterSpec(all.root());
    CHECK(s.outer_diameter_mm == 50);
    CHECK(s.width_mm == 16);
    CHECK(s.hub_diameter_mm == 10);
    CHECK(s.tooth_height_mm == 2.5);
    CHECK(s.rows == 2);
    CHECK(s.teeth_per_row == 9);
    CHECK(s.tooth_width_mm == 4);
    CHECK(s.rake_angle_deg == -5);
    CHECK(s.clearance_angle_deg == 25);
    CHECK(s.stagger_deg == 20);
    CHECK(s.segments == 120);
    CHECK(generateCutter(s).isWatertight());

    const CutterSpec d = parseCutterSpec(YamlDocument::fromString("{}\n", "specs/empty.yaml").root());
    const CutterSpec ref;
    CHECK(d.outer_diameter_mm == ref.outer_diameter_mm);
    CHECK(d.teeth_per_row == ref.teeth_per_row);
    CHECK(d.rake_angle_deg == ref.rake_angle_deg);
    CHECK(d.segments == ref.segments);
}

// --- cup and guide ------------------------------------------------------------------------------------------

TEST_CASE("cutter generator: cup is a single closed shell with the box-shell volume minus the inlet slot") {
    const CupSpec c;  // 60 × 30 × 40 cavity, 2 mm walls, 20 × 14 slot
    const TriMesh m = generateCup(c);
    REQUIRE(m.isValid());
    CHECK(m.isWatertight());
    CHECK(surfaceComponents(m) == 1);
    CHECK(eulerCharacteristic(m) == 2);  // one closed surface of genus 0: the cavity opens through the slot
    const double X = c.inner_size_mm[0], Y = c.inner_size_mm[1], Z = c.inner_size_mm[2], t = c.wall_mm;
    const double expected = ((X + 2 * t) * (Y + 2 * t) * (Z + 2 * t) - X * Y * Z - c.inlet_size_mm[0] * c.inlet_size_mm[1] * t) * 1e-9;
    CHECK(m.volume() == doctest::Approx(expected).epsilon(1e-12));
    CHECK(expected * 1e9 == doctest::Approx(23184.0));
    const Aabb box = m.bounds();
    CHECK(box.lo.z() == doctest::Approx(-t * 1e-3));
    CHECK(box.hi.z() == doctest::Approx((Z + t) * 1e-3));
    CHECK(box.hi.x() == doctest::Approx((0.5 * X + t) * 1e-3));
    CHECK(box.lo.y() == doctest::Approx(-(0.5 * Y + t) * 1e-3));
    // Inside/outside by winding number: the cavity and the slot are outside the solid, the walls inside.
    auto w = [&](double x, double y, double z) { return windingNumber(m, Vec3(x, y, z) * 1e-3); };
    CHECK(w(0, 0, 0.5 * Z) == doctest::Approx(0).scale(1).epsilon(1e-9));           // cavity
    CHECK(w(0, 0, -0.5 * t) == doctest::Approx(0).scale(1).epsilon(1e-9));          // slot
    CHECK(w(0, 0, -2 * t) == doctest::Approx(0).scale(1).epsilon(1e-9));            // below the cup
    CHECK(w(0.5 * X + 0.5 * t, 0, 0.5 * Z) == doctest::Approx(1).epsilon(1e-9));   // side wall
    CHECK(w(0.4 * X, 0, -0.5 * t) == doctest::Approx(1).epsilon(1e-9));            // bottom wall beside the slot
    CHECK(w(0, 0.4 * Y, Z + 0.5 * t) == doctest::Approx(1).epsilon(1e-9));         // roof
}

TEST_CASE("cutter generator: guide is two closed inclined plates with the plate volume") {
    const GuideSpec g;
    const TriMesh m = generateGuide(g);
    REQUIRE(m.isValid());
    CHECK(m.isWatertight());
    CHECK(surfaceComponents(m) == 2);
    CHECK(eulerCharacteristic(m) == 4);  // two spheres
    const double tilt = std::atan(0.5 * (g.top_gap_mm - g.bottom_gap_mm) / g.height_mm);
    const double expected = 2 * g.thickness_mm * g.height_mm * g.length_mm / std::cos(tilt) * 1e-9;
    CHECK(m.volume() == doctest::Approx(expected).epsilon(1e-12));
    const Aabb box = m.bounds();
    CHECK(box.lo.z() == doctest::Approx(0).scale(1).epsilon(1e-15));
    CHECK(box.hi.z() == doctest::Approx(g.height_mm * 1e-3));
    CHECK(box.hi.y() == doctest::Approx(0.5 * g.length_mm * 1e-3));
    CHECK(box.lo.y() == doctest::Approx(-0.5 * g.length_mm * 1e-3));
    CHECK(box.hi.x() == doctest::Approx((0.5 * g.top_gap_mm + g.thickness_mm / std::cos(tilt)) * 1e-3));
    CHECK(box.lo.x() == doctest::Approx(-box.hi.x()));
    // The free channel: the point midway between the plates is outside, a point inside a plate inside.
    CHECK(windingNumber(m, Vec3(0, 0, 0.5 * g.height_mm) * 1e-3) == doctest::Approx(0).scale(1).epsilon(1e-9));
    const double xMid = 0.5 * (0.5 * g.bottom_gap_mm + 0.5 * g.top_gap_mm) + 0.5 * g.thickness_mm / std::cos(tilt);
    CHECK(windingNumber(m, Vec3(xMid, 0, 0.5 * g.height_mm) * 1e-3) == doctest::Approx(1).epsilon(1e-9));
    CHECK(windingNumber(m, Vec3(-xMid, 0, 0.5 * g.height_mm) * 1e-3) == doctest::Approx(1).epsilon(1e-9));
    // Inner faces at ±bottom_gap/2 at z = 0.
    double innerBottom = 1e300;
    for (const Vec3& v : m.vertices)
        if (std::abs(v.z()) < 1e-15) innerBottom = std::min(innerBottom, std::abs(v.x()));
    CHECK(innerBottom == doctest::Approx(0.5 * g.bottom_gap_mm * 1e-3));
}

// --- command and files ----------------------------------------------------------------------------------------

TEST_CASE("cutter generator: make-cutter STL in millimetres round-trips through importMesh") {
    // float32 keeps 24 bits: a coordinate of ≈ 22 mm moves by ≤ 1.3e-6 mm, so the volume changes by at most
    // ≈ surface area (≈ 6e3 mm²) × 1.3e-6 mm ≈ 8e-3 mm³ ≈ 6e-7 of 14e3 mm³; we allow 2e-6.
    const std::string spec = tempPath("spec.yaml"), stl = tempPath("cutter.stl");
    writeText(spec, "type: cutter\nteeth_per_row: 8\n");
    CHECK(makePartCommand({spec, stl, {}}) == 0);
    CutterSpec s;
    s.teeth_per_row = 8;
    const TriMesh ref = generateCutter(s);
    const TriMesh back = importMesh(stl, 1e-3);
    CHECK(back.triangles.size() == ref.triangles.size());
    CHECK(back.isWatertight());
    CHECK(back.volume() == doctest::Approx(ref.volume()).epsilon(2e-6));
    // --set edits the spec like in `sandbox run`.
    CHECK(makePartCommand({spec, stl, {"teeth_per_row=6"}}) == 0);
    CHECK(importMesh(stl, 1e-3).triangles.size() == generateCutter(withTeeth(6)).triangles.size());
    // A missing -o or spec is the command line's to refuse (tests/test_cli.cpp).
    CHECK_THROWS_AS(makePartCommand({tempPath("missing.yaml"), stl, {}}), InputError);
    std::filesystem::remove(spec);
    std::filesystem::remove(stl);
}

TEST_CASE("cutter generator: the asset specs regenerate the committed asset STL files") {
    // assets/README.md: the STL files are make-cutter output of the YAML next to them. A spec edited
    // without regenerating its STL fails here (triangle count or volume).
    const std::string dir = std::string(RASP_SOURCE_DIR) + "/assets/";
    for (const char* name : {"cutter_default", "cutter_8teeth", "cup", "guide"}) {
        CAPTURE(name);
        const TriMesh fromSpec = generatePart(YamlDocument::fromFile(dir + name + ".yaml").root());
        const TriMesh fromFile = importMesh(dir + name + ".stl", 1e-3);
        CHECK(fromSpec.isWatertight());
        CHECK(fromFile.isWatertight());
        CHECK(fromFile.triangles.size() == fromSpec.triangles.size());
        CHECK(fromFile.volume() == doctest::Approx(fromSpec.volume()).epsilon(2e-6));  // float32, as above
    }
    const CutterSpec def = loadCutterSpec(dir + "cutter_default.yaml");
    const CutterSpec ref;
    CHECK(def.outer_diameter_mm == ref.outer_diameter_mm);
    CHECK(def.teeth_per_row == ref.teeth_per_row);
    CHECK(loadCutterSpec(dir + "cutter_8teeth.yaml").teeth_per_row == 8);
}
