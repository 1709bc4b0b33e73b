// Rasp cutter mesh generator. The shape and its conventions are described in cutter_generator.h.
//
// How the mesh is built, and why this way:
// The cutter is a stack of axial bands (plain, row 0, plain, row 1, …, plain). Every band boundary
// carries one ring of root-circle vertices, and all rings use the same angular samples θ_i, which
// contain the base angles (B, F) of every tooth of every row. Then
//   - a plain band is a strip of quads between its two rings;
//   - a tooth band is the same strip with the quads under each tooth left out; the tooth is a prism on
//     those root samples: its outer faces (back spiral, tip edge, rake face) join the rings at B and F,
//     and its two side caps are the tooth profile polygon (spiral, rake, and the root samples from F
//     back to B), triangulated by ear clipping because the profile is not convex;
//   - the end caps join the outer rings at z = ±W/2 to the bore polygon (or to a centre vertex).
// Each edge is thus shared by exactly two faces in opposite directions, by construction, with no welding
// by coordinates. A CSG-style union of a ring and tooth prisms was rejected: it needs robust mesh
// booleans and produces T-junctions that a later weld cannot repair.
//
// Coordinates are computed in millimetres (the spec's unit) and scaled to metres at the end.
#include "sandbox/geometry/cutter_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sandbox/core/errors.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDeg = kPi / 180.0;
constexpr double kMinWedgeDeg = 10.0;        ///< sharper teeth are not plausible cutter teeth
constexpr double kDropFraction = 0.1;        ///< regular root samples this close (× step) to a tooth base are dropped
constexpr double kSameAngle = 1e-9;          ///< tooth base angles closer than this [rad] share one root vertex

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

// --- keys, ranges and validation ------------------------------------------------------------------------

struct DoubleKey {
    const char* key;
    double CutterSpec::*field;
    Range range;
};
struct IntKey {
    const char* key;
    int CutterSpec::*field;
    Range range;
};

const std::vector<DoubleKey>& doubleKeys() {
    static const std::vector<DoubleKey> keys = {
        {"outer_diameter_mm", &CutterSpec::outer_diameter_mm, Range::positive()},
        {"width_mm", &CutterSpec::width_mm, Range::positive()},
        {"hub_diameter_mm", &CutterSpec::hub_diameter_mm, Range::nonNegative()},
        {"tooth_height_mm", &CutterSpec::tooth_height_mm, Range::positive()},
        {"tooth_width_mm", &CutterSpec::tooth_width_mm, Range::positive()},
        {"rake_angle_deg", &CutterSpec::rake_angle_deg, Range::open(-45, 45)},
        {"clearance_angle_deg", &CutterSpec::clearance_angle_deg, Range::open(0, 60)},
        {"stagger_deg", &CutterSpec::stagger_deg, Range::closed(-360, 360)},
    };
    return keys;
}

const std::vector<IntKey>& intKeys() {
    static const std::vector<IntKey> keys = {
        {"rows", &CutterSpec::rows, Range::atLeast(1)},
        {"teeth_per_row", &CutterSpec::teeth_per_row, Range::atLeast(1)},
        {"segments", &CutterSpec::segments, Range::closed(8, 100000)},
    };
    return keys;
}

std::vector<std::string> allowedKeys() {
    std::vector<std::string> keys = {"type"};
    for (const DoubleKey& k : doubleKeys()) keys.push_back(k.key);
    for (const IntKey& k : intKeys()) keys.push_back(k.key);
    return keys;
}

/// A violated rule: the keys involved (the first is the one the message is about) and the message
/// "expected …, found …".
struct Problem {
    std::vector<std::string> keys;
    std::string message;
};

/// Derived tooth geometry in the tooth frame (tip T at polar angle 0). Lengths in mm, angles in rad.
struct ToothShape {
    double rTip = 0, rRoot = 0, rBore = 0;
    double k = 0;          ///< tan(clearance): the back spiral is r(ψ) = rTip·exp(k ψ), ψ ∈ [psiBack, 0]
    double psiBack = 0;    ///< polar angle of B, where the spiral meets the root circle (< 0)
    double phiFront = 0;   ///< polar angle of F, where the rake face meets the root circle
    double footprint = 0;  ///< angular extent of the profile: max(0, phiFront) − psiBack
    double sinRake = 0, cosRake = 0;
};

/// Valid only when the scalar ranges and the radius / rake checks of findProblem hold.
ToothShape toothShape(const CutterSpec& s) {
    ToothShape t;
    t.rTip = 0.5 * s.outer_diameter_mm;
    t.rRoot = t.rTip - s.tooth_height_mm;
    t.rBore = 0.5 * s.hub_diameter_mm;
    t.k = std::tan(s.clearance_angle_deg * kDeg);
    t.psiBack = -std::log(t.rTip / t.rRoot) / t.k;
    // Rake face: from T = (rTip, 0) inwards along d = (−cos γ, −sin γ). First crossing of the root circle,
    // |T + u d| = rRoot:  u² − 2u·rTip·cos γ + rTip² − rRoot² = 0, smaller root.
    t.sinRake = std::sin(s.rake_angle_deg * kDeg);
    t.cosRake = std::cos(s.rake_angle_deg * kDeg);
    const double u = t.rTip * t.cosRake - std::sqrt(t.rRoot * t.rRoot - t.rTip * t.rTip * t.sinRake * t.sinRake);
    t.phiFront = std::atan2(-u * t.sinRake, t.rTip - u * t.cosRake);
    t.footprint = std::max(0.0, t.phiFront) - t.psiBack;
    return t;
}

std::optional<Problem> findProblem(const CutterSpec& s) {
    for (const DoubleKey& k : doubleKeys()) {
        const double v = s.*(k.field);
        if (!std::isfinite(v) || !k.range.contains(v))
            return Problem{{k.key}, "expected a value " + k.range.describe() + ", found " + num(v)};
    }
    for (const IntKey& k : intKeys()) {
        const int v = s.*(k.field);
        if (!k.range.contains(v))
            return Problem{{k.key}, "expected an integer " + k.range.describe() + ", found " + std::to_string(v)};
    }
    const double rTip = 0.5 * s.outer_diameter_mm;
    const double rRoot = rTip - s.tooth_height_mm;
    const double rBore = 0.5 * s.hub_diameter_mm;
    if (!(rRoot > 0))
        return Problem{{"tooth_height_mm", "outer_diameter_mm"},
                       "expected a tooth height below the tip radius outer_diameter_mm/2 = " + num(rTip) +
                           " mm, found " + num(s.tooth_height_mm) + " mm"};
    if (!(rBore < rRoot))
        return Problem{{"hub_diameter_mm", "tooth_height_mm", "outer_diameter_mm"},
                       "expected a bore diameter below the root diameter outer_diameter_mm - 2*tooth_height_mm = " +
                           num(2 * rRoot) + " mm, found " + num(s.hub_diameter_mm) + " mm"};
    if (!(rRoot - rBore > s.tooth_height_mm))
        return Problem{{"tooth_height_mm", "hub_diameter_mm", "outer_diameter_mm"},
                       "expected a tooth height below the ring wall between bore and root circle, i.e. "
                       "tooth_height_mm < (outer_diameter_mm/2 - hub_diameter_mm/2)/2 = " +
                           num(0.5 * (rTip - rBore)) + " mm, found " + num(s.tooth_height_mm) +
                           " mm (wall R_root - R_bore = " + num(rRoot - rBore) + " mm)"};
    if (!(s.rows * s.tooth_width_mm < s.width_mm))
        return Problem{{"tooth_width_mm", "rows", "width_mm"},
                       "expected rows * tooth_width_mm < width_mm = " + num(s.width_mm) +
                           " mm (a plain band between rows and at both ends), found " + std::to_string(s.rows) +
                           " * " + num(s.tooth_width_mm) + " = " + num(s.rows * s.tooth_width_mm) + " mm"};
    const double sinRake = std::sin(s.rake_angle_deg * kDeg);
    if (!(rTip * std::abs(sinRake) < rRoot))
        return Problem{{"rake_angle_deg", "tooth_height_mm"},
                       "expected |rake_angle_deg| < asin(R_root/R_tip) = " +
                           num(std::asin(rRoot / rTip) / kDeg) +
                           " deg so that the rake face reaches the root circle, found " + num(s.rake_angle_deg)};
    const double wedge = 90.0 - s.rake_angle_deg - s.clearance_angle_deg;
    if (!(wedge >= kMinWedgeDeg))
        return Problem{{"clearance_angle_deg", "rake_angle_deg"},
                       "expected rake_angle_deg + clearance_angle_deg <= " + num(90 - kMinWedgeDeg) +
                           " (tooth wedge angle 90 - rake - clearance >= " + num(kMinWedgeDeg) + " deg), found " +
                           num(s.rake_angle_deg) + " + " + num(s.clearance_angle_deg) + " = " +
                           num(s.rake_angle_deg + s.clearance_angle_deg)};
    const ToothShape t = toothShape(s);
    if (!(t.phiFront > t.psiBack))  // a guard: the wedge rule above already keeps F ahead of B
        return Problem{{"rake_angle_deg", "clearance_angle_deg"},
                       "expected the rake face to meet the root circle ahead of the back face (F at " +
                           num(t.phiFront / kDeg) + " deg, B at " + num(t.psiBack / kDeg) +
                           " deg from the tip), found it behind with rake_angle_deg " + num(s.rake_angle_deg)};
    if (!(s.teeth_per_row * t.footprint < kTwoPi))
        return Problem{{"teeth_per_row", "clearance_angle_deg", "tooth_height_mm"},
                       "expected teeth_per_row * tooth footprint < 360 deg (non-overlapping teeth; one tooth spans " +
                           num(t.footprint / kDeg) + " deg, so at most " +
                           std::to_string(static_cast<int>(std::ceil(kTwoPi / t.footprint)) - 1) +
                           " teeth fit; a larger clearance_angle_deg shortens the back face), found " +
                           std::to_string(s.teeth_per_row) + " * " + num(t.footprint / kDeg) + " = " +
                           num(s.teeth_per_row * t.footprint / kDeg) + " deg"};
    return std::nullopt;
}

// --- geometry helpers -----------------------------------------------------------------------------------

struct P2 {
    double x, y;
};

double cross2(const P2& o, const P2& a, const P2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Ear clipping of a simple counter-clockwise polygon; returns index triples into `poly`, each
/// counter-clockwise. O(n²), fine for a tooth profile of a few dozen vertices.
std::vector<std::array<int, 3>> triangulateSimplePolygon(const std::vector<P2>& poly) {
    std::vector<int> left(poly.size());
    for (size_t i = 0; i < poly.size(); ++i) left[i] = static_cast<int>(i);
    std::vector<std::array<int, 3>> out;
    auto insideOrOn = [&](const P2& p, const P2& a, const P2& b, const P2& c) {
        return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
    };
    while (left.size() > 3) {
        const size_t n = left.size();
        bool clipped = false;
        for (size_t i = 0; i < n && !clipped; ++i) {
            const int ia = left[(i + n - 1) % n], ib = left[i], ic = left[(i + 1) % n];
            const P2 &a = poly[ia], &b = poly[ib], &c = poly[ic];
            if (cross2(a, b, c) <= 0) continue;  // reflex or degenerate corner: not an ear
            bool empty = true;
            for (int j : left)
                if (j != ia && j != ib && j != ic && insideOrOn(poly[j], a, b, c)) {
                    empty = false;
                    break;
                }
            if (!empty) continue;
            out.push_back({ia, ib, ic});
            left.erase(left.begin() + static_cast<long>(i));
            clipped = true;
        }
        if (!clipped) throw std::logic_error("generateCutter: tooth profile polygon is not simple (no ear found)");
    }
    out.push_back({left[0], left[1], left[2]});
    return out;
}

double wrapAngle(double a) {
    a = std::fmod(a, kTwoPi);
    if (a < 0) a += kTwoPi;
    if (a >= kTwoPi) a -= kTwoPi;
    return a;
}

/// Distance between two angles on the circle [rad].
double angleGap(double a, double b) {
    const double d = std::abs(wrapAngle(a) - wrapAngle(b));
    return std::min(d, kTwoPi - d);
}

class MeshBuilder {
public:
    int vertex(double x, double y, double z) {
        mesh_.vertices.emplace_back(x, y, z);
        return static_cast<int>(mesh_.vertices.size()) - 1;
    }
    void tri(int a, int b, int c) { mesh_.triangles.push_back({a, b, c}); }
    /// Quad a→b→c→d counter-clockwise seen from outside.
    void quad(int a, int b, int c, int d) {
        tri(a, b, c);
        tri(a, c, d);
    }
    /// Side wall swept by the outline edge p→q (outline counter-clockwise seen from +z, solid on its left)
    /// between two z levels: outward normal (q − p) × ẑ.
    void wall(int pLo, int qLo, int qHi, int pHi) { quad(pLo, qLo, qHi, pHi); }
    TriMesh take() { return std::move(mesh_); }

private:
    TriMesh mesh_;
};

/// Joins an outer ring and an inner ring (both angle-sorted in [0, 2π), counter-clockwise) by a strip of
/// triangles; `up` = the face normal is +z, else −z. Greedy merge by angle: each step advances the ring
/// whose next vertex comes first, which for concentric star-shaped rings gives non-overlapping triangles.
void zipRings(MeshBuilder& mb, const std::vector<int>& outer, const std::vector<double>& outerAngle,
              const std::vector<int>& inner, const std::vector<double>& innerAngle, bool up) {
    const size_t no = outer.size(), ni = inner.size();
    auto next = [](const std::vector<double>& a, size_t i) { return i + 1 < a.size() ? a[i + 1] : a[0] + kTwoPi; };
    size_t i = 0, j = 0;
    auto emit = [&](int a, int b, int c) { up ? mb.tri(a, b, c) : mb.tri(a, c, b); };
    while (i < no || j < ni) {
        const double nextO = i < no ? next(outerAngle, i) : 1e300;
        const double nextI = j < ni ? next(innerAngle, j) : 1e300;
        if (nextO <= nextI) {
            emit(inner[j % ni], outer[i % no], outer[(i + 1) % no]);
            ++i;
        } else {
            emit(inner[j % ni], outer[i % no], inner[(j + 1) % ni]);
            ++j;
        }
    }
}

}  // namespace

// --- public ---------------------------------------------------------------------------------------------

void validateCutterSpec(const CutterSpec& spec) {
    if (auto p = findProblem(spec)) throw InputError("cutter spec (" + p->keys.front() + "): " + p->message);
}

CutterSpec parseCutterSpec(const YamlNode& node) {
    node.expectMap(allowedKeys());
    if (auto type = node.find("type")) type->asEnum({"cutter"});
    CutterSpec s;
    for (const DoubleKey& k : doubleKeys())
        if (auto v = node.optionalDouble(k.key, k.range)) s.*(k.field) = *v;
    for (const IntKey& k : intKeys())
        if (auto v = node.optionalInt(k.key, k.range)) s.*(k.field) = *v;
    if (auto p = findProblem(s)) {
        // Point at the first involved key that the file actually sets; if it sets none of them, the
        // defaults clash with each other and the message goes to the map itself.
        for (const std::string& key : p->keys)
            if (auto n = node.find(key)) n->fail(key == p->keys.front() ? p->message : p->keys.front() + ": " + p->message);
        node.fail(p->keys.front() + " (default): " + p->message);
    }
    return s;
}

CutterSpec loadCutterSpec(const std::string& yamlPath) {
    return parseCutterSpec(YamlDocument::fromFile(yamlPath).root());
}

double cutterTipRadius(const CutterSpec& spec) { return 0.5 * spec.outer_diameter_mm * 1e-3; }

double cutterToothProfileArea(const CutterSpec& spec) {
    validateCutterSpec(spec);
    const ToothShape t = toothShape(spec);
    // Green's theorem, A = ½∮ r² dθ around B → spiral → T → rake → F → root arc → B (counter-clockwise):
    //   spiral, r = rTip e^{kψ}, ψ from psiBack to 0:  ½∫ r² dψ = rTip²(1 − e^{2k psiBack})/(4k) = (rTip² − rRoot²)/(4k)
    //   rake segment T → F (a straight segment sweeps the triangle O,T,F): ½ rTip rRoot sin(phiFront)
    //   root arc F → B (clockwise):                    −½ rRoot² (phiFront − psiBack)
    const double spiral = (t.rTip * t.rTip - t.rRoot * t.rRoot) / (4.0 * t.k);
    const double rake = 0.5 * t.rTip * t.rRoot * std::sin(t.phiFront);
    const double arc = -0.5 * t.rRoot * t.rRoot * (t.phiFront - t.psiBack);
    return (spiral + rake + arc) * 1e-6;  // mm² → m²
}

double cutterVolumeFormula(const CutterSpec& spec) {
    validateCutterSpec(spec);
    const double rRoot = 0.5 * spec.outer_diameter_mm - spec.tooth_height_mm;
    const double rBore = 0.5 * spec.hub_diameter_mm;
    const double ring = kPi * (rRoot * rRoot - rBore * rBore) * spec.width_mm * 1e-9;  // mm³ → m³
    const double teeth = spec.rows * spec.teeth_per_row * cutterToothProfileArea(spec) * spec.tooth_width_mm * 1e-3;
    return ring + teeth;
}

// --- generateCutter, step by step -----------------------------------------------------------------------

namespace {

/// The angular samples θ_i shared by every root ring, and where the tooth base angles fall among them.
struct RootSamples {
    std::vector<double> theta;     ///< sorted, in [0, 2π)
    std::vector<double> baseRep;   ///< distinct tooth base angles, sorted
    std::vector<int> baseCluster;  ///< base angle id → index into baseRep

    /// The sample of base angle baseId (2·tooth + 0 = B, + 1 = F).
    int sampleOf(int baseId) const {
        const double a = baseRep[baseCluster[baseId]];
        return static_cast<int>(std::lower_bound(theta.begin(), theta.end(), a) - theta.begin());
    }
};

/// 1. Angular samples of the root rings. Tooth base angles first (merged when they coincide, e.g. rows
///    staggered by a whole pitch), then the regular samples that are not too close to one of them.
RootSamples rootSamples(const CutterSpec& spec, const ToothShape& ts) {
    const int nRows = spec.rows, nTeeth = spec.teeth_per_row, nSeg = spec.segments;
    const double pitch = kTwoPi / nTeeth, stagger = spec.stagger_deg * kDeg, step = kTwoPi / nSeg;
    const int nBase = 2 * nRows * nTeeth;  // base angle 2·tooth + 0 = B, + 1 = F; tooth = row·nTeeth + j
    std::vector<std::pair<double, int>> base;
    base.reserve(nBase);
    for (int r = 0; r < nRows; ++r)
        for (int j = 0; j < nTeeth; ++j) {
            const double tip = r * stagger + j * pitch;
            const int tooth = r * nTeeth + j;
            base.emplace_back(wrapAngle(tip + ts.psiBack), 2 * tooth);
            base.emplace_back(wrapAngle(tip + ts.phiFront), 2 * tooth + 1);
        }
    std::sort(base.begin(), base.end());
    RootSamples rs;
    std::vector<double>& baseRep = rs.baseRep;
    std::vector<int>& baseCluster = rs.baseCluster;
    baseCluster.resize(nBase);
    for (const auto& [angle, id] : base) {
        if (baseRep.empty() || angle - baseRep.back() > kSameAngle) baseRep.push_back(angle);
        baseCluster[id] = static_cast<int>(baseRep.size()) - 1;
    }
    if (baseRep.size() > 1 && baseRep.front() + kTwoPi - baseRep.back() <= kSameAngle) {  // across 0 = 2π
        const int last = static_cast<int>(baseRep.size()) - 1;
        for (int& c : baseCluster)
            if (c == last) c = 0;
        baseRep.pop_back();
    }
    std::vector<double>& theta = rs.theta;
    theta = baseRep;
    for (int i = 0; i < nSeg; ++i) {
        const double a = i * step;
        const auto it = std::lower_bound(baseRep.begin(), baseRep.end(), a);
        double nearest = 1e300;
        if (it != baseRep.end()) nearest = std::min(nearest, angleGap(a, *it));
        if (it != baseRep.begin()) nearest = std::min(nearest, angleGap(a, *(it - 1)));
        nearest = std::min({nearest, angleGap(a, baseRep.front()), angleGap(a, baseRep.back())});
        if (nearest >= kDropFraction * step) theta.push_back(a);
    }
    std::sort(theta.begin(), theta.end());
    return rs;
}

/// 2. Band boundaries: plain gap g, row, g, row, …, g.
std::vector<double> bandLevels(const CutterSpec& spec) {
    const int nRows = spec.rows;
    const double W = spec.width_mm, wt = spec.tooth_width_mm;
    const double gap = (W - nRows * wt) / (nRows + 1);
    const int nLevels = 2 * nRows + 2;
    std::vector<double> zLevel(nLevels);
    zLevel[0] = -0.5 * W;
    for (int r = 0; r < nRows; ++r) {
        zLevel[2 * r + 1] = -0.5 * W + (r + 1) * gap + r * wt;
        zLevel[2 * r + 2] = zLevel[2 * r + 1] + wt;
    }
    zLevel[nLevels - 1] = 0.5 * W;
    return zLevel;
}

/// The root-circle vertices: one ring per band boundary, all on the samples θ_i.
struct RootRings {
    std::vector<int> ring;
    int nRing = 0;
    /// The vertex of sample i (taken modulo the ring) at band boundary `level`.
    int at(int level, int i) const { return ring[level * nRing + ((i % nRing) + nRing) % nRing]; }
};

RootRings rootRings(MeshBuilder& mb, const ToothShape& ts, const std::vector<double>& theta,
                    const std::vector<double>& zLevel) {
    const int nLevels = static_cast<int>(zLevel.size());
    RootRings rr;
    const int nRing = rr.nRing = static_cast<int>(theta.size());
    rr.ring.resize(static_cast<size_t>(nLevels) * nRing);
    for (int l = 0; l < nLevels; ++l)
        for (int i = 0; i < nRing; ++i)
            rr.ring[l * nRing + i] =
                mb.vertex(ts.rRoot * std::cos(theta[i]), ts.rRoot * std::sin(theta[i]), zLevel[l]);
    return rr;
}

/// 3. One tooth of row r with its tip at angle `tip`: outer faces and side caps; marks the root intervals
///    it covers in covered (row-major).
void addTooth(MeshBuilder& mb, const ToothShape& ts, const RootSamples& rs, const RootRings& rings,
              const std::vector<double>& zLevel, int nSpiral, int r, int tooth, double tip,
              std::vector<char>& covered) {
    const std::vector<double>& theta = rs.theta;
    const int nRing = rings.nRing;
    const int lo = 2 * r + 1, hi = 2 * r + 2;
    const int iB = rs.sampleOf(2 * tooth), iF = rs.sampleOf(2 * tooth + 1);
    // Profile outline B → spiral → T → F (counter-clockwise around the cutter, solid on the left),
    // then the root samples from F back to B close the cap polygon.
    std::vector<P2> poly;
    std::vector<int> vLo, vHi;
    auto addRoot = [&](int i) {
        poly.push_back({std::cos(theta[(i + nRing) % nRing]) * ts.rRoot, std::sin(theta[(i + nRing) % nRing]) * ts.rRoot});
        vLo.push_back(rings.at(lo, i));
        vHi.push_back(rings.at(hi, i));
    };
    auto addNew = [&](double radius, double angle) {
        const double x = radius * std::cos(angle), y = radius * std::sin(angle);
        poly.push_back({x, y});
        vLo.push_back(mb.vertex(x, y, zLevel[lo]));
        vHi.push_back(mb.vertex(x, y, zLevel[hi]));
    };
    addRoot(iB);
    for (int q = 1; q < nSpiral; ++q) {
        const double psi = ts.psiBack * (1.0 - static_cast<double>(q) / nSpiral);
        addNew(ts.rTip * std::exp(ts.k * psi), tip + psi);
    }
    addNew(ts.rTip, tip);  // T, the tip edge
    addRoot(iF);
    const size_t nOuter = poly.size();  // B … F
    for (size_t e = 0; e + 1 < nOuter; ++e) mb.wall(vLo[e], vLo[e + 1], vHi[e + 1], vHi[e]);
    const int span = ((iF - iB) % nRing + nRing) % nRing;  // root intervals under the tooth
    for (int s = 1; s < span; ++s) addRoot(iF - s);
    for (int s = 0; s < span; ++s) {
        char& c = covered[static_cast<size_t>(r) * nRing + (iB + s) % nRing];
        if (c) throw std::logic_error("generateCutter: teeth of one row overlap");
        c = 1;
    }
    for (const auto& t : triangulateSimplePolygon(poly)) {
        mb.tri(vHi[t[0]], vHi[t[1]], vHi[t[2]]);  // cap at the band's upper end, normal +z
        mb.tri(vLo[t[0]], vLo[t[2]], vLo[t[1]]);  // lower end, normal −z
    }
}

/// 4. Root surface: every band, minus the intervals under the teeth of its row.
void addRootSurface(MeshBuilder& mb, const RootRings& rings, int nLevels, const std::vector<char>& covered) {
    const int nRing = rings.nRing;
    for (int b = 0; b + 1 < nLevels; ++b) {
        const bool toothBand = (b % 2) == 1;
        const int row = (b - 1) / 2;
        for (int i = 0; i < nRing; ++i) {
            if (toothBand && covered[static_cast<size_t>(row) * nRing + i]) continue;
            mb.wall(rings.at(b, i), rings.at(b, i + 1), rings.at(b + 1, i + 1), rings.at(b + 1, i));
        }
    }
}

/// 5. Bore and end caps.
void addBoreAndEndCaps(MeshBuilder& mb, const ToothShape& ts, const RootRings& rings,
                       const std::vector<double>& theta, const std::vector<double>& zLevel, int nSeg) {
    const int nRing = rings.nRing, nLevels = static_cast<int>(zLevel.size());
    const double step = kTwoPi / nSeg;
    std::vector<int> outerBottom(nRing), outerTop(nRing);
    for (int i = 0; i < nRing; ++i) {
        outerBottom[i] = rings.at(0, i);
        outerTop[i] = rings.at(nLevels - 1, i);
    }
    if (ts.rBore > 0) {
        std::vector<int> boreBottom(nSeg), boreTop(nSeg);
        std::vector<double> boreAngle(nSeg);
        for (int j = 0; j < nSeg; ++j) {
            boreAngle[j] = j * step;
            const double x = ts.rBore * std::cos(boreAngle[j]), y = ts.rBore * std::sin(boreAngle[j]);
            boreBottom[j] = mb.vertex(x, y, zLevel[0]);
            boreTop[j] = mb.vertex(x, y, zLevel[nLevels - 1]);
        }
        // The hole's outline runs clockwise around the solid material, so walk it backwards.
        for (int j = 0; j < nSeg; ++j) {
            const int p = (j + 1) % nSeg, q = j;
            mb.wall(boreBottom[p], boreBottom[q], boreTop[q], boreTop[p]);
        }
        zipRings(mb, outerTop, theta, boreTop, boreAngle, true);
        zipRings(mb, outerBottom, theta, boreBottom, boreAngle, false);
    } else {
        const int cBottom = mb.vertex(0, 0, zLevel[0]), cTop = mb.vertex(0, 0, zLevel[nLevels - 1]);
        for (int i = 0; i < nRing; ++i) {
            mb.tri(cTop, outerTop[i], outerTop[(i + 1) % nRing]);
            mb.tri(cBottom, outerBottom[(i + 1) % nRing], outerBottom[i]);
        }
    }
}

}  // namespace

TriMesh generateCutter(const CutterSpec& spec) {
    validateCutterSpec(spec);
    const ToothShape ts = toothShape(spec);
    const int nRows = spec.rows, nTeeth = spec.teeth_per_row, nSeg = spec.segments;
    const double pitch = kTwoPi / nTeeth, stagger = spec.stagger_deg * kDeg, step = kTwoPi / nSeg;

    const RootSamples samples = rootSamples(spec, ts);
    const std::vector<double> zLevel = bandLevels(spec);
    const int nLevels = static_cast<int>(zLevel.size());

    MeshBuilder mb;
    const RootRings rings = rootRings(mb, ts, samples.theta, zLevel);

    std::vector<char> covered(static_cast<size_t>(nRows) * rings.nRing, 0);
    const int nSpiral = std::max(2, static_cast<int>(std::ceil(-ts.psiBack / std::min(step, spec.clearance_angle_deg * kDeg))));
    for (int r = 0; r < nRows; ++r)
        for (int j = 0; j < nTeeth; ++j)
            addTooth(mb, ts, samples, rings, zLevel, nSpiral, r, r * nTeeth + j, r * stagger + j * pitch, covered);

    addRootSurface(mb, rings, nLevels, covered);
    addBoreAndEndCaps(mb, ts, rings, samples.theta, zLevel, nSeg);

    TriMesh mesh = mb.take();
    mesh.scale(1e-3);  // mm → m
    return mesh;
}

}  // namespace rasp
