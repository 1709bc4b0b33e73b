// Collection cup and guide generators, part dispatch and the make-cutter command (part_generator.h).
//
// The cup is assembled from planar quads, each given counter-clockwise as seen from outside the solid,
// and the shared corners are merged by bit-identical coordinates (TriMesh::weldIdenticalVertices): every
// corner is computed from the same expression wherever it is used, so the weld is exact and every edge
// ends up shared by two faces. The bottom wall is two rectangular frames (outer face, cavity floor) around
// the slot, joined by the four slot walls; that is what makes the shell a single closed surface.
#include "sandbox/geometry/part_generator.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "sandbox/geometry/cutter_generator.h"
#include "sandbox/core/errors.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxGuideTiltDeg = 75.0;

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

struct Problem {
    std::string key;
    std::string message;  ///< "expected …, found …"
};

/// Reads a sequence of exactly N positive numbers (a size).
template <size_t N>
std::array<double, N> readSize(const YamlNode& n) {
    if (!n.isSequence() || n.size() != N)
        n.failExpected("a sequence of " + std::to_string(N) + " sizes [mm]" + (N == 3 ? " [x, y, z]" : " [x, y]"));
    std::array<double, N> out{};
    const std::vector<YamlNode> items = n.items();
    for (size_t i = 0; i < N; ++i) out[i] = items[i].asDouble(Range::positive());
    return out;
}

void throwIf(const std::optional<Problem>& p, const char* part) {
    if (p) throw InputError(std::string(part) + " spec (" + p->key + "): " + p->message);
}

/// Reports a spec problem at the key's line if the file sets the key, else at the map.
void failAt(const YamlNode& node, const Problem& p) {
    if (auto n = node.find(p.key)) n->fail(p.message);
    node.fail(p.key + " (default): " + p.message);
}

// --- cup ------------------------------------------------------------------------------------------------

std::optional<Problem> cupProblem(const CupSpec& s) {
    const char* axes[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i)
        if (!(s.inner_size_mm[i] > 0) || !std::isfinite(s.inner_size_mm[i]))
            return Problem{"inner_size_mm", std::string("expected a cavity ") + axes[i] + " size > 0, found " +
                                                num(s.inner_size_mm[i])};
    if (!(s.wall_mm > 0) || !std::isfinite(s.wall_mm))
        return Problem{"wall_mm", "expected a value > 0, found " + num(s.wall_mm)};
    for (int i = 0; i < 2; ++i)
        if (!(s.inlet_size_mm[i] > 0) || !(s.inlet_size_mm[i] < s.inner_size_mm[i]))
            return Problem{"inlet_size_mm", std::string("expected an inlet ") + axes[i] +
                                                " size in (0, inner_size_mm " + axes[i] + " = " +
                                                num(s.inner_size_mm[i]) + ") so that the floor surrounds the slot, found " +
                                                num(s.inlet_size_mm[i])};
    return std::nullopt;
}

class QuadSoup {
public:
    /// Quad a→b→c→d, counter-clockwise seen from outside the solid.
    void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
        const int i = static_cast<int>(mesh_.vertices.size());
        mesh_.vertices.insert(mesh_.vertices.end(), {a, b, c, d});
        mesh_.triangles.push_back({i, i + 1, i + 2});
        mesh_.triangles.push_back({i, i + 2, i + 3});
    }
    /// The side faces (and optionally the top, +z) of the box [lo, hi]. `inward`: normals point into the
    /// box (the box is a hole in the solid).
    void boxFaces(const Vec3& lo, const Vec3& hi, bool withTop, bool inward) {
        auto c = [&](int sx, int sy, int sz) { return Vec3(sx ? hi.x() : lo.x(), sy ? hi.y() : lo.y(), sz ? hi.z() : lo.z()); };
        auto face = [&](const Vec3& a, const Vec3& b, const Vec3& cc, const Vec3& d) {
            inward ? quad(a, d, cc, b) : quad(a, b, cc, d);
        };
        face(c(0, 0, 0), c(0, 0, 1), c(0, 1, 1), c(0, 1, 0));  // −x
        face(c(1, 0, 0), c(1, 1, 0), c(1, 1, 1), c(1, 0, 1));  // +x
        face(c(0, 0, 0), c(1, 0, 0), c(1, 0, 1), c(0, 0, 1));  // −y
        face(c(0, 1, 0), c(0, 1, 1), c(1, 1, 1), c(1, 1, 0));  // +y
        if (withTop) face(c(0, 0, 1), c(1, 0, 1), c(1, 1, 1), c(0, 1, 1));  // +z
    }
    /// The horizontal frame at height z between the rectangles |x| ≤ ox, |y| ≤ oy and |x| ≤ ix, |y| ≤ iy,
    /// facing +z (`up`) or −z.
    void frame(double ox, double oy, double ix, double iy, double z, bool up) {
        const Vec3 o[4] = {{-ox, -oy, z}, {ox, -oy, z}, {ox, oy, z}, {-ox, oy, z}};
        const Vec3 in[4] = {{-ix, -iy, z}, {ix, -iy, z}, {ix, iy, z}, {-ix, iy, z}};
        for (int k = 0; k < 4; ++k) {
            const int n = (k + 1) % 4;
            up ? quad(o[k], o[n], in[n], in[k]) : quad(o[k], in[k], in[n], o[n]);
        }
    }
    TriMesh take() {
        mesh_.weldIdenticalVertices();
        return std::move(mesh_);
    }

private:
    TriMesh mesh_;
};

// --- guide ----------------------------------------------------------------------------------------------

std::optional<Problem> guideProblem(const GuideSpec& s) {
    const std::pair<const char*, double> values[] = {{"length_mm", s.length_mm},       {"height_mm", s.height_mm},
                                                     {"thickness_mm", s.thickness_mm}, {"bottom_gap_mm", s.bottom_gap_mm},
                                                     {"top_gap_mm", s.top_gap_mm}};
    for (const auto& [key, v] : values)
        if (!(v > 0) || !std::isfinite(v)) return Problem{key, "expected a value > 0, found " + num(v)};
    const double tiltDeg = std::atan(0.5 * (s.top_gap_mm - s.bottom_gap_mm) / s.height_mm) * 180.0 / kPi;
    if (!(std::abs(tiltDeg) < kMaxGuideTiltDeg))
        return Problem{"top_gap_mm", "expected plates tilted less than " + num(kMaxGuideTiltDeg) +
                                         " deg from vertical, i.e. |top_gap_mm - bottom_gap_mm| < 2*height_mm*tan " +
                                         num(kMaxGuideTiltDeg) + " deg = " +
                                         num(2 * s.height_mm * std::tan(kMaxGuideTiltDeg * kPi / 180.0)) +
                                         " mm, found a tilt of " + num(tiltDeg) + " deg"};
    return std::nullopt;
}

/// Prism over the convex counter-clockwise polygon `poly` (points (u, v)), extruded along w ∈ [w0, w1];
/// (u, v, w) is a right-handed frame.
TriMesh convexPrism(const std::vector<std::array<double, 2>>& poly, double w0, double w1) {
    TriMesh m;
    const int n = static_cast<int>(poly.size());
    for (const auto& p : poly) m.vertices.emplace_back(p[0], p[1], w0);
    for (const auto& p : poly) m.vertices.emplace_back(p[0], p[1], w1);
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        m.triangles.push_back({i, j, n + j});  // side: (edge) × ŵ is outward for a counter-clockwise polygon
        m.triangles.push_back({i, n + j, n + i});
    }
    for (int i = 1; i + 1 < n; ++i) {
        m.triangles.push_back({n, n + i, n + i + 1});  // w1 cap, normal +ŵ
        m.triangles.push_back({0, i + 1, i});          // w0 cap, normal −ŵ
    }
    return m;
}

struct BuiltPart {
    std::string type;
    TriMesh mesh;
    double tipRadius = 0;  ///< cutters only [m]
};

BuiltPart generateAnyPart(const YamlNode& node) {
    node.expectAnyMap();
    const std::string type = node.requireEnum("type", "kind of part: cutter, cup or guide", {"cutter", "cup", "guide"});
    BuiltPart part;
    part.type = type;
    if (type == "cutter") {
        const CutterSpec s = parseCutterSpec(node);
        part.mesh = generateCutter(s);
        part.tipRadius = cutterTipRadius(s);
    } else if (type == "cup") {
        part.mesh = generateCup(parseCupSpec(node));
    } else {
        part.mesh = generateGuide(parseGuideSpec(node));
    }
    return part;
}

}  // namespace

// --- public ---------------------------------------------------------------------------------------------

CupSpec parseCupSpec(const YamlNode& node) {
    node.expectMap({"type", "inner_size_mm", "wall_mm", "inlet_size_mm"});
    if (auto type = node.find("type")) type->asEnum({"cup"});
    CupSpec s;
    if (auto n = node.find("inner_size_mm")) s.inner_size_mm = readSize<3>(*n);
    s.wall_mm = node.optionalDouble("wall_mm", Range::positive()).value_or(s.wall_mm);
    if (auto n = node.find("inlet_size_mm")) s.inlet_size_mm = readSize<2>(*n);
    if (auto p = cupProblem(s)) failAt(node, *p);
    return s;
}

GuideSpec parseGuideSpec(const YamlNode& node) {
    node.expectMap({"type", "length_mm", "height_mm", "thickness_mm", "bottom_gap_mm", "top_gap_mm"});
    if (auto type = node.find("type")) type->asEnum({"guide"});
    GuideSpec s;
    s.length_mm = node.optionalDouble("length_mm", Range::positive()).value_or(s.length_mm);
    s.height_mm = node.optionalDouble("height_mm", Range::positive()).value_or(s.height_mm);
    s.thickness_mm = node.optionalDouble("thickness_mm", Range::positive()).value_or(s.thickness_mm);
    s.bottom_gap_mm = node.optionalDouble("bottom_gap_mm", Range::positive()).value_or(s.bottom_gap_mm);
    s.top_gap_mm = node.optionalDouble("top_gap_mm", Range::positive()).value_or(s.top_gap_mm);
    if (auto p = guideProblem(s)) failAt(node, *p);
    return s;
}

TriMesh generateCup(const CupSpec& spec) {
    throwIf(cupProblem(spec), "cup");
    const double X = 0.5 * spec.inner_size_mm[0], Y = 0.5 * spec.inner_size_mm[1], Z = spec.inner_size_mm[2];
    const double t = spec.wall_mm;
    const double sx = 0.5 * spec.inlet_size_mm[0], sy = 0.5 * spec.inlet_size_mm[1];
    const double OX = X + t, OY = Y + t;
    QuadSoup q;
    q.boxFaces({-OX, -OY, -t}, {OX, OY, Z + t}, true, false);  // outer walls and roof
    q.frame(OX, OY, sx, sy, -t, false);                         // outer bottom face around the slot
    q.boxFaces({-X, -Y, 0}, {X, Y, Z}, true, true);             // cavity walls and ceiling
    q.frame(X, Y, sx, sy, 0, true);                             // cavity floor around the slot
    q.boxFaces({-sx, -sy, -t}, {sx, sy, 0}, false, true);       // slot walls
    TriMesh mesh = q.take();
    mesh.scale(1e-3);
    return mesh;
}

TriMesh generateGuide(const GuideSpec& spec) {
    throwIf(guideProblem(spec), "guide");
    const double H = spec.height_mm, L = spec.length_mm;
    const double b = 0.5 * spec.bottom_gap_mm, top = 0.5 * spec.top_gap_mm;
    const double cosTilt = std::cos(std::atan((top - b) / H));
    const double w = spec.thickness_mm / cosTilt;  // horizontal width of a plate
    // Right plate in (u, v) = (x, z), counter-clockwise; the left plate is its mirror image x → −x (order
    // reversed to stay counter-clockwise). Extruded along w, then (x, z, w) → world (x, −w, z), a rotation.
    const std::vector<std::array<double, 2>> right = {{b, 0}, {b + w, 0}, {top + w, H}, {top, H}};
    const std::vector<std::array<double, 2>> left = {{-top, H}, {-top - w, H}, {-b - w, 0}, {-b, 0}};
    Mat3 toWorld;
    toWorld << 1, 0, 0,  //
        0, 0, -1,        //
        0, 1, 0;
    TriMesh mesh = convexPrism(right, -0.5 * L, 0.5 * L);
    mesh.append(convexPrism(left, -0.5 * L, 0.5 * L));
    mesh.transform(toWorld, Vec3::Zero());
    mesh.scale(1e-3);
    return mesh;
}

TriMesh generatePart(const YamlNode& spec) { return generateAnyPart(spec).mesh; }

int makePartCommand(const MakePartOptions& opt) {
    // The command line is read in sandbox/cli (CLI11); these names keep the body as it was.
    const std::string &specPath = opt.specPath, &outPath = opt.outPath;
    const std::vector<std::string>& sets = opt.overrides;

    YamlDocument doc = YamlDocument::fromFile(specPath);
    doc.applyOverrides(sets);
    BuiltPart part = generateAnyPart(doc.root());
    TriMesh mm = part.mesh;
    mm.scale(1e3);  // the STL is in millimetres, like the spec
    writeStlBinary(mm, outPath, "mm");

    const Aabb box = mm.bounds();
    std::ostringstream line;
    line.precision(6);
    line << outPath << ": " << part.type << ", " << mm.triangles.size() << " triangles, watertight "
         << (mm.isWatertight() ? "yes" : "no") << ", volume " << mm.volume() << " mm^3, bbox [" << box.lo.x() << ", "
         << box.hi.x() << "] x [" << box.lo.y() << ", " << box.hi.y() << "] x [" << box.lo.z() << ", " << box.hi.z()
         << "] mm";
    if (part.type == "cutter") line << ", tip radius " << part.tipRadius * 1e3 << " mm";
    std::printf("%s\n", line.str().c_str());
    return 0;
}

}  // namespace rasp
