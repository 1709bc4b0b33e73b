#include "sandbox/engine/world_build.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <unordered_map>

#include "sandbox/core/errors.h"
#include "sandbox/geometry/mesh_collider.h"
#include "sandbox/geometry/mesh_import.h"
#include "sandbox/geometry/tri_mesh.h"

namespace rasp {

namespace {
constexpr double kPi = 3.14159265358979323846;

double sphereMass(double rho, double r) { return rho * 4.0 / 3.0 * kPi * r * r * r; }

int materialIndex(const Scene& s, const std::string& name, const std::string& where) {
    for (size_t m = 0; m < s.materials.size(); ++m)
        if (s.materials[m].name == name) return int(m);
    throw InputError(s.file + ": " + where + ": unknown material '" + name + "'");
}

void addParticle(World& w, const ParticleEntry& e, int mat, int clump) {
    const double m = sphereMass(w.materials[mat].density, e.radius);
    w.x.push_back(e.position);
    w.v.push_back(e.velocity);
    w.omega.push_back(e.omega);
    w.radius.push_back(e.radius);
    w.mass.push_back(m);
    w.effMass.push_back(m);
    w.invMass.push_back(1.0 / m);
    w.invInertia.push_back(1.0 / (0.4 * m * e.radius * e.radius));  // solid sphere I = 2/5 m r²
    w.material.push_back(uint16_t(mat));
    w.clump.push_back(clump);
}

void truncateParticles(World& w, size_t n) {
    w.x.resize(n); w.v.resize(n); w.omega.resize(n); w.radius.resize(n); w.mass.resize(n);
    w.effMass.resize(n); w.invMass.resize(n); w.invInertia.resize(n); w.material.resize(n); w.clump.resize(n);
}

double drawRadius(const RadiusDist& d, std::mt19937_64& rng) {
    switch (d.kind) {
        case RadiusDist::Kind::Constant: return d.value;
        case RadiusDist::Kind::Uniform: return std::uniform_real_distribution<double>(d.min, d.max)(rng);
        case RadiusDist::Kind::Normal: {
            std::normal_distribution<double> nd(d.mean, d.std);
            for (int k = 0; k < 1000; ++k) {  // truncated normal by rejection
                const double r = nd(rng);
                if (r >= d.min && r <= d.max) return r;
            }
            return std::clamp(d.mean, d.min, d.max);
        }
    }
    return d.value;
}

/// True if a sphere at c with radius r would overlap a tool surface.
bool hitsTool(const World& w, const Vec3& c, double r) {
    std::vector<TriangleHit> hits;
    for (const Tool& t : w.tools) {
        if (t.collider) {
            t.collider->query(t.pose.rotation.transpose() * (c - t.pose.origin), r, hits);
            if (!hits.empty()) return true;
        } else {
            const Vec3 n = t.pose.rotation * t.planeNormalLocal;
            if ((c - t.pose.origin).dot(n) < r) return true;
        }
    }
    return false;
}

/// True if a sphere at c with radius r overlaps the swept volume of tool t (see ParticleGroupDef::carveTools).
bool insideSweptTool(const Tool& t, const Vec3& c, double r) {
    if (t.hasEnvelope) return t.nearEnvelope(c, r);
    if (t.collider) {
        std::vector<TriangleHit> hits;
        t.collider->query(t.pose.rotation.transpose() * (c - t.pose.origin), r, hits);
        return !hits.empty();
    }
    return (c - t.pose.origin).dot(t.pose.rotation * t.planeNormalLocal) < r;
}

/// Random sequential addition into a box: uniform random centres, rejected if overlapping an existing
/// sphere or a tool. RSA jams near a solid fraction of 0.38 (Torquato 2002), so dense beds are made by
/// filling loosely and settling.
void fillBox(World& w, const Scene& s, const ParticleGroupDef& g, int mat, size_t groupIndex) {
    std::mt19937_64 rng(g.seed);
    const double boxVol = (g.boxMax - g.boxMin).prod();
    const double rMaxDist = g.radius.kind == RadiusDist::Kind::Constant ? g.radius.value : g.radius.max;
    const double cell = 2.0 * rMaxDist;
    auto key = [&](const Vec3& p) {
        const int64_t ix = int64_t(std::floor(p.x() / cell)), iy = int64_t(std::floor(p.y() / cell)),
                      iz = int64_t(std::floor(p.z() / cell));
        return (ix * 73856093) ^ (iy * 19349663) ^ (iz * 83492791);
    };
    std::unordered_multimap<int64_t, int> grid;
    // Existing particles (other groups) take part in the overlap test.
    double rExisting = 0;
    for (size_t i = 0; i < w.size(); ++i) {
        grid.emplace(key(w.x[i]), int(i));
        rExisting = std::max(rExisting, w.radius[i]);
    }
    if (rExisting > rMaxDist) {
        // A coarse cell would miss neighbours: fall back to a cell sized for the largest radius.
        throw InputError(s.file + ": particles." + std::to_string(groupIndex) +
                         ".fill: existing particles are larger than this group's; list larger groups last");
    }
    const size_t first = w.size();
    double solid = 0;
    int placed = 0;
    long long failures = 0;
    const long long maxFailures = 2000000;
    while (true) {
        if (g.count > 0 && placed >= g.count) break;
        if (g.count == 0 && solid / boxVol >= g.packingFraction) break;
        const double r = drawRadius(g.radius, rng);
        Vec3 c;
        for (int a = 0; a < 3; ++a)
            c[a] = std::uniform_real_distribution<double>(g.boxMin[a] + r, g.boxMax[a] - r)(rng);
        bool ok = !hitsTool(w, c, r);
        const int64_t base[3] = {int64_t(std::floor(c.x() / cell)), int64_t(std::floor(c.y() / cell)),
                                 int64_t(std::floor(c.z() / cell))};
        for (int dz = -1; dz <= 1 && ok; ++dz)
            for (int dy = -1; dy <= 1 && ok; ++dy)
                for (int dx = -1; dx <= 1 && ok; ++dx) {
                    const int64_t k = ((base[0] + dx) * 73856093) ^ ((base[1] + dy) * 19349663) ^
                                      ((base[2] + dz) * 83492791);
                    auto range = grid.equal_range(k);
                    for (auto it = range.first; it != range.second && ok; ++it) {
                        const int j = it->second;
                        const double rs = r + w.radius[j];
                        if ((w.x[j] - c).squaredNorm() < rs * rs) ok = false;
                    }
                }
        if (!ok) {
            if (++failures > maxFailures) {
                std::ostringstream m;
                m << s.file << ": particles." << groupIndex << ".fill: placed only " << placed
                  << " particles (solid fraction " << solid / boxVol
                  << ") before random placement jammed; random sequential addition stops near 0.38: "
                     "enlarge the box (and settle) or ask for fewer particles";
                throw InputError(m.str());
            }
            continue;
        }
        ParticleEntry e;
        e.position = c;
        e.radius = r;
        e.velocity = g.velocity;
        addParticle(w, e, mat, -1);
        grid.emplace(key(c), int(w.size() - 1));
        solid += 4.0 / 3.0 * kPi * r * r * r;
        ++placed;
    }
    // Number the new spheres in spatial order (cells of one diameter, z-major): neighbours in space are
    // then mostly neighbours in memory, which keeps the force loop's partner reads in cache.
    std::vector<ParticleEntry> placedEntries;
    for (size_t i = first; i < w.size(); ++i) {
        ParticleEntry e;
        e.position = w.x[i];
        e.velocity = w.v[i];
        e.radius = w.radius[i];
        placedEntries.push_back(e);
    }
    auto cellOf = [&](const Vec3& p) {
        return std::array<int64_t, 3>{int64_t(std::floor(p.z() / cell)), int64_t(std::floor(p.y() / cell)),
                                      int64_t(std::floor(p.x() / cell))};
    };
    std::stable_sort(placedEntries.begin(), placedEntries.end(),
                     [&](const ParticleEntry& a, const ParticleEntry& b) { return cellOf(a.position) < cellOf(b.position); });
    truncateParticles(w, first);
    for (const ParticleEntry& e : placedEntries) addParticle(w, e, mat, -1);
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
}
}  // namespace

std::vector<ParticleEntry> readParticleCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read particle file '" + path + "'");
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string expected = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius";
    if (line != expected)
        throw InputError(path + ":1: expected the header '" + expected + "', found '" + line + "'");
    std::vector<ParticleEntry> out;
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const auto cells = splitCsv(line);
        if (cells.size() != 11)
            throw InputError(path + ":" + std::to_string(lineNo) + ": expected 11 columns, found " +
                             std::to_string(cells.size()));
        double v[11];
        for (int c = 0; c < 11; ++c) {
            char* end = nullptr;
            v[c] = std::strtod(cells[c].c_str(), &end);
            if (end == cells[c].c_str() || *end != '\0' || !std::isfinite(v[c]))
                throw InputError(path + ":" + std::to_string(lineNo) + ": column " + std::to_string(c + 1) +
                                 ": expected a finite number, found '" + cells[c] + "'");
        }
        if (v[10] <= 0)
            throw InputError(path + ":" + std::to_string(lineNo) + ": radius must be > 0, found " + cells[10]);
        ParticleEntry e;
        e.position = Vec3(v[1], v[2], v[3]);
        e.velocity = Vec3(v[4], v[5], v[6]);
        e.omega = Vec3(v[7], v[8], v[9]);
        e.radius = v[10];
        out.push_back(e);
    }
    return out;
}

namespace {
/// The materials and the coefficients of every interaction pair, both orders.
void addMaterialPairs(World& w, const Scene& s) {
    w.materials = s.materials;
    w.nMaterials = int(s.materials.size());
    w.pairs.assign(size_t(w.nMaterials) * w.nMaterials, PairCoeffs{});
    w.pairDefined.assign(w.pairs.size(), 0);
    for (const PairDef& p : s.pairs) {
        const int a = materialIndex(s, p.materialA, "interactions");
        const int b = materialIndex(s, p.materialB, "interactions");
        const PairCoeffs c = makePairCoeffs(s.materials[a], s.materials[b], p);
        w.pairs[size_t(a) * w.nMaterials + b] = c;
        w.pairs[size_t(b) * w.nMaterials + a] = c;
        w.pairDefined[size_t(a) * w.nMaterials + b] = w.pairDefined[size_t(b) * w.nMaterials + a] = 1;
    }
}

/// A rotating mesh tool's envelope: the cylinder about its axis that the mesh sweeps.
void fitEnvelope(Tool& tool) {
    const ToolDef& d = tool.def;
    tool.hasEnvelope = true;
    tool.envelopeAxis = d.rotation.axis.normalized();
    double lo = 1e300, hi = -1e300, r2 = 0;
    for (const Vec3& v : tool.collider->mesh().vertices) {
        const Vec3 dv = tool.pose.rotation * v + tool.pose.origin - tool.pose.axisPoint;
        const double a = dv.dot(tool.envelopeAxis);
        lo = std::min(lo, a);
        hi = std::max(hi, a);
        r2 = std::max(r2, dv.squaredNorm() - a * a);
    }
    // The mesh lies within these bounds up to rounding; a hair of slack keeps the test conservative.
    const double slack = 1e-9 + 1e-9 * std::sqrt(r2);
    tool.envelopeRadius = std::sqrt(r2) + slack;
    tool.envelopeAxialMin = lo - slack;
    tool.envelopeAxialMax = hi + slack;
}

/// Tool t of the scene at t = 0: its shape's collider (none for a plane) and pose.
Tool makeTool(const Scene& s, size_t t) {
    const ToolDef& d = s.tools[t];
    Tool tool;
    tool.def = d;
    tool.material = materialIndex(s, d.material, "tools." + std::to_string(t));
    tool.initialRotation =
        Eigen::AngleAxisd(d.orientationAngleDeg * kPi / 180.0, d.orientationAxis.normalized()).toRotationMatrix();
    switch (d.shape) {
        case ToolDef::Shape::Plane:
            tool.planeNormalLocal = d.planeNormal.normalized();  // local frame; orientation turns it
            break;
        case ToolDef::Shape::Box: tool.collider = std::make_shared<MeshCollider>(makeBoxMesh(d.boxSize)); break;
        case ToolDef::Shape::Cylinder:
            tool.collider = std::make_shared<MeshCollider>(
                makeCylinderMesh(d.cylinderRadius, d.cylinderHeight, d.cylinderSegments));
            break;
        case ToolDef::Shape::Mesh:
            tool.collider = std::make_shared<MeshCollider>(importMesh(d.meshFile, d.meshScale));
            break;
        case ToolDef::Shape::Part: tool.collider = std::make_shared<MeshCollider>(*d.partMesh); break;
    }
    tool.pose = toolPoseAt(tool, 0.0);
    if (tool.collider && d.rotation.enabled) fitEnvelope(tool);
    return tool;
}

/// Clump c of the scene: its mass and inertia from its spheres (scaled to its given mass), and its
/// spheres as particles.
void addClump(World& w, const Scene& s, size_t c) {
    const ClumpDef& d = s.clumps[c];
    const int mat = materialIndex(s, d.material, "clumps." + std::to_string(c));
    Clump cl;
    cl.name = d.name;
    const double rho = s.materials[mat].density;
    double m = 0;
    Vec3 com = Vec3::Zero();
    for (const ClumpSphere& sp : d.spheres) {
        const double mk = sphereMass(rho, sp.radius);
        m += mk;
        com += mk * sp.offset;
    }
    com /= m;
    Mat3 inertia = Mat3::Zero();
    for (const ClumpSphere& sp : d.spheres) {
        const double mk = sphereMass(rho, sp.radius);
        const Vec3 r = sp.offset - com;
        // Parallel-axis theorem: I = Σ [2/5 m r_s² 1 + m (|r|² 1 − r rᵀ)]
        inertia += 0.4 * mk * sp.radius * sp.radius * Mat3::Identity() +
                   mk * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
    }
    const double scale = d.mass ? *d.mass / m : 1.0;
    cl.mass = m * scale;
    cl.inertiaBody = inertia * scale;
    cl.x = d.position + com;
    cl.v = d.velocity;
    for (const ClumpSphere& sp : d.spheres) {
        ParticleEntry e;
        e.position = d.position + sp.offset;
        e.velocity = d.velocity;
        e.radius = sp.radius;
        addParticle(w, e, mat, int(c));
        w.effMass.back() = cl.mass;
        cl.members.push_back(int(w.size() - 1));
        cl.bodyOffsets.push_back(sp.offset - com);
    }
    w.clumps.push_back(cl);
}

/// Particle group g of the scene: a list, a bed file (less what its carve tools sweep) or a random fill.
void addParticleGroup(World& w, const Scene& s, size_t g) {
    const ParticleGroupDef& d = s.particles[g];
    const int mat = materialIndex(s, d.material, "particles." + std::to_string(g));
    switch (d.kind) {
        case ParticleGroupDef::Kind::List:
            for (const ParticleEntry& e : d.entries) addParticle(w, e, mat, -1);
            break;
        case ParticleGroupDef::Kind::File: {
            if (d.file.empty())
                throw InputError(s.file + ": particles." + std::to_string(g) + ": the bed scene '" + d.bedScene +
                                 "' has not been run (sandbox run does that first)");
            std::vector<const Tool*> carve;
            for (const std::string& name : d.carveTools)
                for (const Tool& t : w.tools)
                    if (t.def.name == name) carve.push_back(&t);
            for (const ParticleEntry& e : readParticleCsv(d.file)) {
                bool removed = false;
                for (const Tool* t : carve) removed = removed || insideSweptTool(*t, e.position, e.radius);
                if (!removed) addParticle(w, e, mat, -1);
            }
            break;
        }
        case ParticleGroupDef::Kind::Fill: fillBox(w, s, d, mat, g); break;
    }
}

/// Every pair that can meet needs its interaction entry (no silent defaults for physics).
void checkPairsDefined(const World& w, const Scene& s) {
    std::vector<char> used(w.nMaterials, 0);
    for (uint16_t m : w.material) used[m] = 1;
    for (int a = 0; a < w.nMaterials; ++a) {
        if (!used[a]) continue;
        for (int b = 0; b < w.nMaterials; ++b) {
            bool needed = used[b];
            for (const Tool& t : w.tools) needed = needed || t.material == b;
            if (needed && !w.pairDefined[size_t(a) * w.nMaterials + b])
                throw InputError(s.file + ": interactions: missing the pair [" + w.materials[a].name + ", " +
                                 w.materials[b].name + "] (particles of '" + w.materials[a].name +
                                 "' can touch '" + w.materials[b].name + "')");
        }
    }
}
}  // namespace

World buildWorld(const Scene& s) {
    World w;
    addMaterialPairs(w, s);
    w.gravity = s.gravity;
    w.fluid = s.fluid;
    w.dt = s.time.dt;

    for (size_t t = 0; t < s.tools.size(); ++t) w.tools.push_back(makeTool(s, t));

    // Clumps first, so random fills avoid them.
    for (size_t c = 0; c < s.clumps.size(); ++c) addClump(w, s, c);
    for (size_t g = 0; g < s.particles.size(); ++g) addParticleGroup(w, s, g);
    const size_t n = w.size();
    w.invEffMass.resize(n);
    for (size_t i = 0; i < n; ++i) w.invEffMass[i] = 1.0 / w.effMass[i];
    w.force.assign(n, Vec3::Zero());
    w.torque.assign(n, Vec3::Zero());
    w.toolContacts.assign(n, {});

    checkPairsDefined(w, s);
    return w;
}

}  // namespace rasp
