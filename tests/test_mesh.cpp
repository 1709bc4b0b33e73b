// Triangle meshes, mesh import, exact sphere–triangle contact, Bullet-backed mesh collider.
// Every check names its independent reference and its tolerance.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "sandbox/geometry/bullet_settings.h"
#include "sandbox/core/errors.h"
#include "sandbox/geometry/mesh_collider.h"
#include "sandbox/geometry/mesh_import.h"
#include "sandbox/geometry/sphere_triangle.h"
#include "sandbox/geometry/tri_mesh.h"

using namespace rasp;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------------
// Independent closest-point reference: orthogonal projection onto the plane, kept if its barycentric
// coordinates (solved by Cramer's rule on the 2×2 Gram system) are all ≥ 0, otherwise the nearest of
// the three segment closest points (clamped parameter). A different algorithm from Ericson's region
// walk, used only here.
struct RefClosest {
    Vec3 point;
    TriFeature feature;
};

RefClosest refSegment(const Vec3& p, const Vec3& s, const Vec3& t, TriFeature edge, TriFeature fs, TriFeature ft) {
    const Vec3 d = t - s;
    double u = (p - s).dot(d) / d.squaredNorm();
    if (u <= 0) return {s, fs};
    if (u >= 1) return {t, ft};
    return {s + u * d, edge};
}

RefClosest refClosest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 e0 = b - a, e1 = c - a, w = p - a;
    const double g00 = e0.dot(e0), g01 = e0.dot(e1), g11 = e1.dot(e1);
    const double r0 = w.dot(e0), r1 = w.dot(e1);
    const double det = g00 * g11 - g01 * g01;
    const double v = (r0 * g11 - r1 * g01) / det;
    const double ww = (g00 * r1 - g01 * r0) / det;
    if (v >= 0 && ww >= 0 && v + ww <= 1) return {a + v * e0 + ww * e1, TriFeature::Face};
    const RefClosest cand[3] = {
        refSegment(p, a, b, TriFeature::Edge01, TriFeature::Vertex0, TriFeature::Vertex1),
        refSegment(p, b, c, TriFeature::Edge12, TriFeature::Vertex1, TriFeature::Vertex2),
        refSegment(p, c, a, TriFeature::Edge20, TriFeature::Vertex2, TriFeature::Vertex0),
    };
    RefClosest best = cand[0];
    for (const RefClosest& r : cand)
        if ((p - r.point).squaredNorm() < (p - best.point).squaredNorm()) best = r;
    return best;
}

// Reference: dense barycentric sampling. With N subdivisions every triangle point is within
// h = longestEdge / N of a sample (each sub-triangle is similar to the triangle, scaled by 1/N).
double sampledDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int N) {
    double best = 1e300;
    for (int i = 0; i <= N; ++i)
        for (int j = 0; i + j <= N; ++j) {
            const Vec3 q = a + (double(i) / N) * (b - a) + (double(j) / N) * (c - a);
            best = std::min(best, (p - q).squaredNorm());
        }
    return std::sqrt(best);
}

double longestEdge(const Vec3& a, const Vec3& b, const Vec3& c) {
    return std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
}

// Brute force over all triangles: the deepest candidate (largest overlap) or none.
bool bruteDeepest(const TriMesh& m, const Vec3& c, double r, TriangleHit& best) {
    bool any = false;
    for (int t = 0; t < int(m.triangles.size()); ++t) {
        TriangleHit h;
        const auto& tri = m.triangles[t];
        if (sphereTriangleContact(c, r, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]], t, h)) {
            if (!any || h.overlap > best.overlap) best = h;
            any = true;
        }
    }
    return any;
}

// Flat n×n grid of squares of side `cell` in z = 0 from (0,0); diagonals all in one direction (each
// interior vertex shared by 6 triangles) or alternating "union jack" (8 or 4).
TriMesh makeGrid(int n, double cell, bool alternating) {
    TriMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) m.vertices.emplace_back(i * cell, j * cell, 0.0);
    auto id = [n](int i, int j) { return j * (n + 1) + i; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int v00 = id(i, j), v10 = id(i + 1, j), v11 = id(i + 1, j + 1), v01 = id(i, j + 1);
            if (!alternating || (i + j) % 2 == 0) {
                m.triangles.push_back({v00, v10, v11});
                m.triangles.push_back({v00, v11, v01});
            } else {
                m.triangles.push_back({v00, v10, v01});
                m.triangles.push_back({v10, v11, v01});
            }
        }
    return m;
}

int trianglesAtVertex(const TriMesh& m, int v) {
    int k = 0;
    for (const auto& t : m.triangles) k += (t[0] == v || t[1] == v || t[2] == v);
    return k;
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("rasp_test_mesh_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    f << text;
}

}  // namespace

// ===================================================================================================
TEST_CASE("closest point on a triangle: Ericson vs projection/segment reference and dense sampling") {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    // A scalene acute, an obtuse and a thin (but not degenerate) triangle, away from the origin.
    const Vec3 tris[][3] = {
        {Vec3(0.1, 0.2, 0.3), Vec3(1.1, 0.3, 0.2), Vec3(0.4, 0.9, 0.5)},
        {Vec3(-0.5, 0.0, 1.0), Vec3(1.5, 0.1, 1.2), Vec3(0.2, 0.3, 0.9)},
        {Vec3(2.0, 2.0, 2.0), Vec3(3.0, 2.1, 2.0), Vec3(2.5, 2.06, 2.01)},
    };
    int counts[7] = {};
    for (const auto& T : tris) {
        const Vec3 &a = T[0], &b = T[1], &c = T[2];
        const Vec3 centroid = (a + b + c) / 3.0;
        const double L = longestEdge(a, b, c);
        // Tight reference: 4000 random points in a box 3× the triangle size; distance to 1e-12 m, point
        // to 1e-9 m (the closest point is unique), same feature.
        for (int k = 0; k < 4000; ++k) {
            const Vec3 p = centroid + 1.5 * L * Vec3(U(rng), U(rng), U(rng));
            TriFeature f;
            const Vec3 q = closestPointOnTriangle(p, a, b, c, &f);
            const RefClosest ref = refClosest(p, a, b, c);
            CHECK(std::abs((p - q).norm() - (p - ref.point).norm()) <= 1e-12);
            CHECK((q - ref.point).norm() <= 1e-9);
            ++counts[int(f)];
            // Random points land on a region boundary with probability ~0: features must agree.
            CHECK(f == ref.feature);
        }
        // Sampling reference: N = 300 (h = L/300); distance must not exceed the best sample
        // (+1e-12: nothing on the triangle is closer) and must be within h of it.
        const int N = 300;
        const double h = L / N;
        for (int k = 0; k < 60; ++k) {
            const Vec3 p = centroid + 1.5 * L * Vec3(U(rng), U(rng), U(rng));
            const double d = (p - closestPointOnTriangle(p, a, b, c)).norm();
            const double ds = sampledDistance(p, a, b, c, N);
            CHECK(d <= ds + 1e-12);
            CHECK(d >= ds - h);
        }
    }
    // The random points visited every region.
    for (int f = 0; f < 7; ++f) CHECK(counts[f] > 0);

    // Classification at constructed points (reference: Voronoi regions of the features by construction).
    const Vec3 a(0, 0, 0), b(2, 0, 0), c(0.5, 1.5, 0);
    const Vec3 n = (b - a).cross(c - a).normalized();
    auto feat = [&](const Vec3& p) {
        TriFeature f;
        closestPointOnTriangle(p, a, b, c, &f);
        return f;
    };
    const Vec3 centroid = (a + b + c) / 3.0;
    CHECK(feat(centroid + 0.7 * n) == TriFeature::Face);
    CHECK(feat(centroid - 0.7 * n) == TriFeature::Face);
    auto outwardPerp = [&](const Vec3& s, const Vec3& t) {  // in-plane, away from the triangle
        Vec3 d = (t - s).cross(n).normalized();
        if (d.dot(centroid - s) > 0) d = -d;
        return d;
    };
    CHECK(feat(0.5 * (a + b) + 0.3 * outwardPerp(a, b) + 0.2 * n) == TriFeature::Edge01);
    CHECK(feat(0.5 * (b + c) + 0.3 * outwardPerp(b, c) - 0.2 * n) == TriFeature::Edge12);
    CHECK(feat(0.5 * (c + a) + 0.3 * outwardPerp(c, a) + 0.1 * n) == TriFeature::Edge20);
    CHECK(feat(a - 0.3 * ((b - a).normalized() + (c - a).normalized()) + 0.2 * n) == TriFeature::Vertex0);
    CHECK(feat(b - 0.3 * ((a - b).normalized() + (c - b).normalized()) + 0.2 * n) == TriFeature::Vertex1);
    CHECK(feat(c - 0.3 * ((a - c).normalized() + (b - c).normalized()) + 0.2 * n) == TriFeature::Vertex2);
    TriFeature f;
    CHECK((closestPointOnTriangle(c - 0.3 * ((a - c).normalized() + (b - c).normalized()), a, b, c, &f) - c).norm() == 0.0);
}

TEST_CASE("sphereTriangleContact: overlap, two-sided normal, centre on the plane, degenerate triangle") {
    // Reference: analytic plane distance. Tolerance 1e-15 m (values of order 1e-3 m).
    const Vec3 a(0, 0, 0), b(0.01, 0, 0), c(0, 0.01, 0);  // normal +z
    const double r = 1e-3;
    TriangleHit h;
    REQUIRE(sphereTriangleContact(Vec3(0.002, 0.003, 0.0007), r, a, b, c, 5, h));
    CHECK(h.feature == TriFeature::Face);
    CHECK(h.triangle == 5);
    CHECK(std::abs(h.overlap - 0.0003) <= 1e-15);
    CHECK((h.normal - Vec3::UnitZ()).norm() <= 1e-15);
    CHECK((h.point - Vec3(0.002, 0.003, 0)).norm() <= 1e-15);
    // Back side: the mesh is a surface, contact from below pushes down.
    REQUIRE(sphereTriangleContact(Vec3(0.002, 0.003, -0.0007), r, a, b, c, 5, h));
    CHECK((h.normal + Vec3::UnitZ()).norm() <= 1e-15);
    CHECK(std::abs(h.overlap - 0.0003) <= 1e-15);
    // Centre exactly on the triangle: winding normal, overlap = r.
    REQUIRE(sphereTriangleContact(Vec3(0.002, 0.003, 0.0), r, a, b, c, 5, h));
    CHECK((h.normal - Vec3::UnitZ()).norm() <= 1e-15);
    CHECK(h.overlap == r);
    // Centre exactly on an edge: winding normal too.
    REQUIRE(sphereTriangleContact(Vec3(0.005, 0.0, 0.0), r, a, b, c, 5, h));
    CHECK(h.feature == TriFeature::Edge01);
    CHECK((h.normal - Vec3::UnitZ()).norm() <= 1e-15);
    // Beyond the edge in the plane: in-plane normal −y, overlap r − 0.0004.
    REQUIRE(sphereTriangleContact(Vec3(0.005, -0.0004, 0.0), r, a, b, c, 5, h));
    CHECK((h.normal + Vec3::UnitY()).norm() <= 1e-12);
    CHECK(std::abs(h.overlap - 0.0006) <= 1e-15);
    // Tangent (distance == r) and beyond: no contact.
    CHECK_FALSE(sphereTriangleContact(Vec3(0.002, 0.003, r), r, a, b, c, 5, h));
    CHECK_FALSE(sphereTriangleContact(Vec3(0.002, 0.003, 2 * r), r, a, b, c, 5, h));
    // Degenerate (collinear) triangle: edge contacts only, finite results, no contact on it.
    const Vec3 d0(0, 0, 0), d1(0.01, 0, 0), d2(0.02, 0, 0);
    REQUIRE(sphereTriangleContact(Vec3(0.015, 0.0, 0.0006), r, d0, d1, d2, 0, h));
    CHECK(std::abs(h.overlap - 0.0004) <= 1e-15);
    CHECK(h.normal.allFinite());
    CHECK((h.normal - Vec3::UnitZ()).norm() <= 1e-12);
    CHECK_FALSE(sphereTriangleContact(Vec3(0.015, 0.0, 0.0), r, d0, d1, d2, 0, h));
    const Vec3 z(0.01, 0.01, 0.01);
    CHECK(sphereTriangleContact(Vec3(0.01, 0.01, 0.0105), r, z, z, z, 0, h));  // all three vertices equal
    CHECK(h.feature == TriFeature::Vertex0);
    CHECK(std::abs(h.overlap - 0.0005) <= 1e-15);
}

TEST_CASE("box and cylinder meshes: watertight, analytic volume and bounds") {
    // Reference: V = xyz for the box (exact to 1e-12 relative), polygon prism (n/2) r² sin(2π/n) h for
    // the cylinder (1e-12 relative), bounds from the definitions (1e-15 m).
    const Vec3 size(0.3, 0.2, 0.1);
    const TriMesh box = makeBoxMesh(size);
    CHECK(box.triangles.size() == 12);
    CHECK(box.vertices.size() == 8);
    CHECK(box.isWatertight());
    CHECK(std::abs(box.volume() - 0.3 * 0.2 * 0.1) <= 1e-12 * 0.006);
    CHECK(std::abs(box.area() - 2 * (0.06 + 0.03 + 0.02)) <= 1e-15);
    const Aabb bb = box.bounds();
    CHECK((bb.lo + 0.5 * size).norm() <= 1e-15);
    CHECK((bb.hi - 0.5 * size).norm() <= 1e-15);
    // Every face normal points away from the centre (outward).
    for (int t = 0; t < 12; ++t) {
        const auto& tri = box.triangles[t];
        const Vec3 centroid = (box.vertices[tri[0]] + box.vertices[tri[1]] + box.vertices[tri[2]]) / 3.0;
        CHECK(box.faceNormal(t).dot(centroid) > 0);
    }

    for (int n : {3, 7, 32, 100}) {
        const double r = 0.05, h = 0.12;
        const TriMesh cyl = makeCylinderMesh(r, h, n);
        CAPTURE(n);
        CHECK(cyl.triangles.size() == size_t(4 * n));
        CHECK(cyl.isWatertight());
        const double ref = 0.5 * n * r * r * std::sin(2 * kPi / n) * h;
        CHECK(std::abs(cyl.volume() - ref) <= 1e-12 * ref);
        const Aabb cb = cyl.bounds();
        CHECK(std::abs(cb.lo.z() + h / 2) <= 1e-15);
        CHECK(std::abs(cb.hi.z() - h / 2) <= 1e-15);
        CHECK(std::abs(cb.hi.x() - r) <= 1e-15);  // vertex at φ = 0
        CHECK(cb.hi.y() <= r + 1e-15);
    }

    // A reversed triangle breaks watertightness (same directed edge twice), so does a hole.
    TriMesh bad = box;
    std::swap(bad.triangles[0][1], bad.triangles[0][2]);
    CHECK_FALSE(bad.isWatertight());
    bad = box;
    bad.triangles.pop_back();
    CHECK_FALSE(bad.isWatertight());

    // transform: rotation + translation keeps the volume; a mirror keeps it positive (winding flipped).
    TriMesh moved = box;
    const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    moved.transform(R, Vec3(5, -3, 2));
    CHECK(std::abs(moved.volume() - 0.006) <= 1e-12);
    CHECK(moved.isWatertight());
    TriMesh mirrored = box;
    mirrored.transform(Vec3(-1, 1, 1).asDiagonal(), Vec3::Zero());
    CHECK(std::abs(mirrored.volume() - 0.006) <= 1e-15);
    TriMesh scaled = box;
    scaled.scale(1e-3);
    CHECK(std::abs(scaled.volume() - 0.006e-9) <= 1e-24);
}

TEST_CASE("mesh import: STL binary round trip, ASCII STL, OBJ in mm, PLY, errors") {
    // Reference: the generated box (dyadic sizes are exact in the STL's float32, so volume and bounds
    // must match to 1e-15; a non-dyadic box matches to float32 rounding, 1e-6 relative).
    {
        const Vec3 size(0.5, 0.25, 0.125);
        const std::string path = tempPath("box.stl");
        writeStlBinary(makeBoxMesh(size), path);
        CHECK_FALSE(std::filesystem::exists(path + ".tmp"));
        const TriMesh m = importMesh(path, 1.0);
        CHECK(m.triangles.size() == 12);
        CHECK(m.vertices.size() == 8);  // corners merged (JoinIdenticalVertices + DropNormals)
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - 0.5 * 0.25 * 0.125) <= 1e-15);
        CHECK((m.bounds().lo + 0.5 * size).norm() <= 1e-15);
        CHECK((m.bounds().hi - 0.5 * size).norm() <= 1e-15);
        const TriMesh mm = importMesh(path, 1e-3);  // scale applies to coordinates
        CHECK(std::abs(mm.volume() - 0.5 * 0.25 * 0.125 * 1e-9) <= 1e-24);
        std::filesystem::remove(path);
    }
    {
        const TriMesh ref = makeCylinderMesh(0.03, 0.1, 24);
        const std::string path = tempPath("cyl.stl");
        writeStlBinary(ref, path);
        const TriMesh m = importMesh(path, 1.0);
        CHECK(m.triangles.size() == ref.triangles.size());
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - ref.volume()) <= 1e-6 * ref.volume());
        CHECK((m.bounds().hi - ref.bounds().hi).norm() <= 1e-7);
        std::filesystem::remove(path);
    }
    {
        // Hand-written OBJ: a 10 mm cube in millimetres, quads (triangulated on import), scale 1e-3.
        const std::string path = tempPath("cube.obj");
        writeText(path,
                  "# 10 mm cube\n"
                  "v 0 0 0\nv 10 0 0\nv 10 10 0\nv 0 10 0\nv 0 0 10\nv 10 0 10\nv 10 10 10\nv 0 10 10\n"
                  "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
        const TriMesh m = importMesh(path, 1e-3);
        CHECK(m.triangles.size() == 12);
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - 1e-6) <= 1e-18);  // (0.01 m)³
        CHECK((m.bounds().lo - Vec3::Zero()).norm() <= 1e-15);
        CHECK((m.bounds().hi - Vec3::Constant(0.01)).norm() <= 1e-15);
        std::filesystem::remove(path);
    }
    {
        // Hand-written ASCII STL: a right tetrahedron with unit legs, V = 1/6.
        const std::string path = tempPath("tet.stl");
        writeText(path,
                  "solid tet\n"
                  "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
                  "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\n"
                  "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 1\nvertex 0 1 0\nendloop\nendfacet\n"
                  "facet normal 1 1 1\nouter loop\nvertex 1 0 0\nvertex 0 1 0\nvertex 0 0 1\nendloop\nendfacet\n"
                  "endsolid tet\n");
        const TriMesh m = importMesh(path, 1.0);
        CHECK(m.triangles.size() == 4);
        CHECK(m.vertices.size() == 4);
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - 1.0 / 6.0) <= 1e-15);
        std::filesystem::remove(path);
    }
    {
        // Hand-written ASCII PLY: the same tetrahedron, V = 1/6.
        const std::string path = tempPath("tet.ply");
        writeText(path,
                  "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                  "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                  "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
        const TriMesh m = importMesh(path, 1.0);
        CHECK(m.triangles.size() == 4);
        CHECK(m.isWatertight());
        CHECK(std::abs(m.volume() - 1.0 / 6.0) <= 1e-15);
        std::filesystem::remove(path);
    }
    // Errors name the file (and carry assimp's or our reason).
    auto messageOf = [](const std::string& path, double scale) -> std::string {
        try {
            importMesh(path, scale);
        } catch (const InputError& e) {
            return e.what();
        }
        return "";
    };
    const std::string missing = tempPath("does_not_exist.stl");
    std::string msg = messageOf(missing, 1.0);
    CHECK(msg.find("cannot read mesh '" + missing + "'") == 0);
    CHECK(msg.size() > missing.size() + 22);  // a reason follows
    const std::string garbage = tempPath("garbage.stl");
    writeText(garbage, "this is not a mesh\n");
    msg = messageOf(garbage, 1.0);
    CHECK(msg.find("cannot read mesh '" + garbage + "'") == 0);
    std::filesystem::remove(garbage);
    const std::string noFaces = tempPath("nofaces.obj");
    writeText(noFaces, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    msg = messageOf(noFaces, 1.0);
    CHECK(msg.find("cannot read mesh '" + noFaces + "'") == 0);
    std::filesystem::remove(noFaces);
    const std::string nanObj = tempPath("nan.obj");
    writeText(nanObj, "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    msg = messageOf(nanObj, 1.0);  // (assimp's JoinIdenticalVertices would silently merge it away)
    CHECK(msg.find("cannot read mesh '" + nanObj + "': vertex 2 ") == 0);
    std::filesystem::remove(nanObj);
    const std::string ok = tempPath("ok.stl");
    writeStlBinary(makeBoxMesh(Vec3(1, 1, 1)), ok);
    msg = messageOf(ok, 0.0);
    CHECK(msg.find("cannot read mesh '" + ok + "': scale") == 0);
    std::filesystem::remove(ok);
    // An unwritable STL path is an InputError naming the path.
    CHECK_THROWS_AS(writeStlBinary(makeBoxMesh(Vec3(1, 1, 1)), "/nonexistent_dir_rasp/x.stl"), InputError);
}

TEST_CASE("mesh collider dedup: flat square and flat grids give one contact, analytic overlap") {
    // Reference: a flat surface z = 0 under a sphere whose centre projects inside it has exactly one
    // contact, overlap r − |h|, normal ±z, point = (x, y, 0). Tolerances 1e-12 (m, and unit normal).
    const double r = 1e-3;
    SUBCASE("two-triangle square") {
        const double L = 0.01;
        TriMesh sq;
        sq.vertices = {Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(L, L, 0), Vec3(0, L, 0)};
        sq.triangles = {{0, 1, 2}, {0, 2, 3}};  // shared diagonal 0–2
        const MeshCollider col(sq);
        std::vector<TriangleHit> hits;
        const double h = 0.9e-3;
        const Vec3 centres[] = {
            Vec3(0.007, 0.003, h),             // face interior of triangle 0
            Vec3(0.005, 0.005, h),             // exactly over the shared diagonal
            Vec3(0.005 + 1e-10, 0.005, h),     // 0.1 nm off the diagonal
            Vec3(0.0053, 0.005, h),            // 0.3 mm off: neighbour's edge point would be a ghost
            Vec3(0.0049, 0.0051, h),           // the other side
            Vec3(0.009, 0.009, h),             // near the corner vertex 2, inside
        };
        for (const Vec3& c : centres) {
            CAPTURE(c.transpose());
            col.query(c, r, hits);
            REQUIRE(hits.size() == 1);
            CHECK(std::abs(hits[0].overlap - (r - h)) <= 1e-12);
            CHECK((hits[0].normal - Vec3::UnitZ()).norm() <= 1e-12);
            CHECK((hits[0].point - Vec3(c.x(), c.y(), 0)).norm() <= 1e-12);
        }
        col.query(centres[0], r, hits);
        CHECK(hits[0].feature == TriFeature::Face);
        CHECK(hits[0].triangle == 0);
        // From below: same, normal −z.
        col.query(Vec3(0.005, 0.005, -h), r, hits);
        REQUIRE(hits.size() == 1);
        CHECK((hits[0].normal + Vec3::UnitZ()).norm() <= 1e-12);
        // Over the outer corner vertex 0 exactly: one contact at the vertex.
        col.query(Vec3(0, 0, h), r, hits);
        REQUIRE(hits.size() == 1);
        CHECK(hits[0].point.norm() <= 1e-15);
        CHECK(std::abs(hits[0].overlap - (r - h)) <= 1e-12);
        // Beyond the outer edge y < 0: one edge contact, overlap r − √(h² + dy²).
        col.query(Vec3(0.005, -0.0003, 0.0005), r, hits);
        REQUIRE(hits.size() == 1);
        CHECK(std::abs(hits[0].overlap - (r - std::hypot(0.0003, 0.0005))) <= 1e-12);
        CHECK(isEdge(hits[0].feature));
        // Far away: nothing.
        col.query(Vec3(0.005, 0.005, 0.002), r, hits);
        CHECK(hits.empty());
    }
    SUBCASE("4x4 grids: vertex shared by 6 and by 8 triangles, edges, random positions") {
        const double cell = 0.004;
        for (bool alternating : {false, true}) {
            CAPTURE(alternating);
            const TriMesh grid = makeGrid(4, cell, alternating);
            REQUIRE(grid.triangles.size() == 32);
            const int centreVertex = 2 * 5 + 2;  // (2, 2): interior
            const int otherVertex = 1 * 5 + 2;   // (2, 1): interior
            CHECK(trianglesAtVertex(grid, centreVertex) == (alternating ? 8 : 6));
            CHECK(trianglesAtVertex(grid, otherVertex) == (alternating ? 4 : 6));
            const MeshCollider col(grid);
            std::vector<TriangleHit> hits;
            const double h = 0.6e-3;
            const Vec3 special[] = {
                Vec3(2 * cell, 2 * cell, h),           // interior vertex (6 or 8 triangles)
                Vec3(2 * cell, 1 * cell, h),           // interior vertex (6 or 4)
                Vec3(2.5 * cell, 2 * cell, h),         // axis-parallel interior edge
                Vec3(1.5 * cell, 1.5 * cell, h),       // cell centre: on a diagonal
                Vec3(2 * cell + 1e-4, 2 * cell, h),    // near a vertex
            };
            for (const Vec3& c : special) {
                CAPTURE(c.transpose());
                col.query(c, r, hits);
                REQUIRE(hits.size() == 1);
                CHECK(std::abs(hits[0].overlap - (r - h)) <= 1e-12);
                CHECK((hits[0].normal - Vec3::UnitZ()).norm() <= 1e-12);
            }
            std::mt19937_64 rng(7 + alternating);
            std::uniform_real_distribution<double> X(0.5 * cell, 3.5 * cell), H(-0.95 * r, 0.95 * r);
            for (int k = 0; k < 2000; ++k) {
                double hz = H(rng);
                if (std::abs(hz) < 1e-6) hz = 1e-6;
                const Vec3 c(X(rng), X(rng), hz);
                col.query(c, r, hits);
                REQUIRE(hits.size() == 1);
                CHECK(std::abs(hits[0].overlap - (r - std::abs(hz))) <= 1e-12);
                CHECK((hits[0].normal - Vec3(0, 0, hz > 0 ? 1 : -1)).norm() <= 1e-12);
                CHECK((hits[0].point - Vec3(c.x(), c.y(), 0)).norm() <= 1e-12);
            }
        }
    }
}

TEST_CASE("mesh collider dedup: convex ridge gives one contact, concave V gives two") {
    // Reference: analytic distances to the ridge line / to the two planes. Tolerance 1e-12.
    const double L = 0.01, r = 1e-3;
    SUBCASE("convex ridge along y") {
        const double s = 0.004;  // each face drops s over L
        TriMesh m;
        m.vertices = {Vec3(0, -L, 0), Vec3(0, L, 0), Vec3(-L, 0, -s), Vec3(L, 0, -s)};
        m.triangles = {{0, 1, 2}, {1, 0, 3}};  // both normals up (−x/+x tilted)
        REQUIRE(m.faceNormal(0).z() > 0);
        REQUIRE(m.faceNormal(1).z() > 0);
        const MeshCollider col(m);
        std::vector<TriangleHit> hits;
        // Straight above the ridge: both triangles' closest points are the same ridge point.
        col.query(Vec3(0, 0, 0.7e-3), r, hits);
        REQUIRE(hits.size() == 1);
        CHECK(isEdge(hits[0].feature));
        CHECK(std::abs(hits[0].overlap - 0.3e-3) <= 1e-12);
        CHECK((hits[0].normal - Vec3::UnitZ()).norm() <= 1e-12);
        // Slightly to the +x side but inside the ridge's normal cone: one edge contact.
        const Vec3 c1(0.1e-3, 0.001, 0.7e-3);
        col.query(c1, r, hits);
        REQUIRE(hits.size() == 1);
        CHECK(std::abs(hits[0].overlap - (r - std::hypot(c1.x(), c1.z()))) <= 1e-12);
        CHECK((hits[0].point - Vec3(0, c1.y(), 0)).norm() <= 1e-12);
        // Well inside face B's normal region: one face contact from B, overlap r − plane distance.
        const Vec3 nB = m.faceNormal(1);
        const Vec3 c2 = Vec3(0.004, 0.0, -s * 0.4) + 0.5e-3 * nB;
        col.query(c2, r, hits);
        REQUIRE(hits.size() == 1);
        CHECK(hits[0].triangle == 1);
        CHECK(hits[0].feature == TriFeature::Face);
        CHECK(std::abs(hits[0].overlap - 0.5e-3) <= 1e-12);
        CHECK((hits[0].normal - nB).norm() <= 1e-12);
    }
    SUBCASE("concave V along y (45 degree faces)") {
        TriMesh m;
        m.vertices = {Vec3(0, -L, 0), Vec3(0, L, 0), Vec3(-L, 0, L), Vec3(L, 0, L)};
        m.triangles = {{0, 1, 2}, {1, 0, 3}};  // normals up and into the valley
        REQUIRE(m.faceNormal(0).z() > 0);
        REQUIRE(m.faceNormal(1).z() > 0);
        const MeshCollider col(m);
        std::vector<TriangleHit> hits;
        const double h = 1.2e-3;  // centre on the bisector, distance h/√2 to each face
        col.query(Vec3(0, 0.001, h), r, hits);
        REQUIRE(hits.size() == 2);
        std::sort(hits.begin(), hits.end(), [](const TriangleHit& a, const TriangleHit& b) { return a.triangle < b.triangle; });
        for (int k = 0; k < 2; ++k) {
            CHECK(hits[k].feature == TriFeature::Face);
            CHECK(hits[k].triangle == k);
            CHECK(std::abs(hits[k].overlap - (r - h / std::sqrt(2.0))) <= 1e-12);
            CHECK((hits[k].normal - m.faceNormal(k)).norm() <= 1e-12);
        }
        // Off the bisector so that only face 1 (x > 0) is within r: one contact.
        const Vec3 c = Vec3(0.004, 0, 0.004) + 0.6e-3 * m.faceNormal(1);
        col.query(c, r, hits);
        REQUIRE(hits.size() == 1);
        CHECK(hits[0].triangle == 1);
        CHECK(std::abs(hits[0].overlap - 0.4e-3) <= 1e-12);
    }
}

TEST_CASE("mesh collider on a closed box: exterior one contact, interior edges/corners several") {
    // Reference: analytic distance to an axis-aligned box. Outside: one contact, overlap
    // r − |c − clamp(c)|, point clamp(c). Inside: one face contact per face closer than r, overlap
    // r − (half − |c_k|). Tolerance 1e-12 m.
    const Vec3 size(0.02, 0.03, 0.04);
    const Vec3 half = 0.5 * size;
    const MeshCollider col(makeBoxMesh(size));
    const double r = 1e-3;
    std::vector<TriangleHit> hits;
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int exterior = 0, interiorMulti = 0;
    for (int k = 0; k < 20000; ++k) {
        // Centres within 1.5 r of the surface, biased towards edges and corners.
        Vec3 c;
        for (int d = 0; d < 3; ++d) {
            const double u = U(rng);
            c[d] = (std::abs(u) > 0.6) ? std::copysign(half[d], u) + 1.5 * r * U(rng) : u * half[d];
        }
        const Vec3 q = c.cwiseMax(-half).cwiseMin(half);
        col.query(c, r, hits);
        const bool inside = (c.cwiseAbs().array() < half.array()).all();
        if (!inside) {
            const double dist = (c - q).norm();
            if (dist >= r) {
                CHECK(hits.empty());
                continue;
            }
            ++exterior;
            REQUIRE(hits.size() == 1);
            CHECK(std::abs(hits[0].overlap - (r - dist)) <= 1e-12);
            CHECK((hits[0].point - q).norm() <= 1e-12);
            if (dist > 1e-9) {
                CHECK((hits[0].normal - (c - q) / dist).norm() <= 1e-9);
            }
        } else {
            std::vector<double> expected;
            for (int d = 0; d < 3; ++d)
                for (double sgn : {-1.0, 1.0}) {
                    const double gap = half[d] - sgn * c[d];
                    if (gap < r) expected.push_back(r - gap);
                }
            std::vector<double> got;
            for (const TriangleHit& h : hits) got.push_back(h.overlap);
            std::sort(expected.begin(), expected.end());
            std::sort(got.begin(), got.end());
            REQUIRE(got.size() == expected.size());
            for (size_t i = 0; i < got.size(); ++i) CHECK(std::abs(got[i] - expected[i]) <= 1e-12);
            interiorMulti += got.size() > 1;
        }
    }
    CHECK(exterior > 1000);
    CHECK(interiorMulti > 100);
    // An inner corner: three contacts.
    col.query(half - Vec3::Constant(0.5e-3), r, hits);
    CHECK(hits.size() == 3);
}

TEST_CASE("mesh collider finds every contact Bullet's tree must report (vs brute force), far from origin") {
    // Reference: brute force over all triangles (sphereTriangleContact): contact exists ⇔ query is
    // non-empty, and the deepest overlap agrees exactly. A convex mesh seen from outside has exactly one
    // contact. The mesh sits 100 m from the origin to stress Bullet's quantised boxes.
    TriMesh cyl = makeCylinderMesh(0.05, 0.08, 64);
    const Vec3 offset(100.0, -50.0, 3.0);
    cyl.translate(offset);
    const MeshCollider col(cyl);
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<TriangleHit> hits;
    int contacts = 0;
    for (int k = 0; k < 20000; ++k) {
        const double r = 0.5e-3 * (1.0 + U(rng) * 0.5);
        const Vec3 c = offset + Vec3(0.052 * U(rng), 0.052 * U(rng), 0.042 * U(rng));
        col.query(c, r, hits);
        TriangleHit best;
        const bool any = bruteDeepest(cyl, c, r, best);
        REQUIRE(any == !hits.empty());
        if (!any) continue;
        ++contacts;
        double deepest = 0;
        for (const TriangleHit& h : hits) deepest = std::max(deepest, h.overlap);
        CHECK(std::abs(deepest - best.overlap) <= 1e-12);
        // Outside the (convex) prism: exactly one contact. Inside ⇒ faces of the concave interior.
        const Vec3 cl = c - offset;
        const double apothem = 0.05 * std::cos(kPi / 64);
        bool outside = std::abs(cl.z()) > 0.04;
        for (int i = 0; i < 64 && !outside; ++i) {
            const double phi = 2 * kPi * (i + 0.5) / 64;
            outside = cl.x() * std::cos(phi) + cl.y() * std::sin(phi) > apothem;
        }
        if (outside) CHECK(hits.size() == 1);
    }
    CHECK(contacts > 500);
}

TEST_CASE("mesh collider: query in the local frame of a rotated and translated mesh") {
    // The caller maps the world centre into the collider's local frame (x_l = Rᵀ(x_w − t)) and the
    // results back. Reference: brute force on the mesh transformed into the world frame; overlap and
    // contact point agree to 1e-12 m.
    const TriMesh local = makeCylinderMesh(0.02, 0.05, 20);
    const MeshCollider col(local);
    const Mat3 R = Eigen::AngleAxisd(1.1, Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    const Vec3 t(0.4, -0.2, 1.3);
    TriMesh world = local;
    world.transform(R, t);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<TriangleHit> hits;
    int n = 0;
    for (int k = 0; k < 5000; ++k) {
        const double r = 1e-3;
        const Vec3 cw = t + R * Vec3(0.021 * U(rng), 0.021 * U(rng), 0.026 * U(rng));
        col.query(R.transpose() * (cw - t), r, hits);
        TriangleHit best;
        const bool any = bruteDeepest(world, cw, r, best);
        REQUIRE(any == !hits.empty());
        if (!any) continue;
        ++n;
        const TriangleHit* deepest = &hits[0];
        for (const TriangleHit& h : hits)
            if (h.overlap > deepest->overlap) deepest = &h;
        CHECK(std::abs(deepest->overlap - best.overlap) <= 1e-12);
        CHECK((R * deepest->point + t - best.point).norm() <= 1e-12);
        CHECK((R * deepest->normal - best.normal).norm() <= 1e-9);
    }
    CHECK(n > 500);
}

TEST_CASE("mesh collider: concurrent const queries equal serial ones") {
    // Reference: the serial results, bitwise.
    const MeshCollider col(makeCylinderMesh(0.05, 0.1, 48));
    const int N = 20000;
    std::vector<Vec3> centres(N);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (Vec3& c : centres) c = Vec3(0.052 * U(rng), 0.052 * U(rng), 0.052 * U(rng));
    const double r = 2e-3;
    std::vector<std::vector<TriangleHit>> serial(N), parallel(N);
    for (int i = 0; i < N; ++i) col.query(centres[i], r, serial[i]);
#pragma omp parallel
    {
        std::vector<TriangleHit> buf;
#pragma omp for schedule(dynamic, 64)
        for (int i = 0; i < N; ++i) {
            col.query(centres[i], r, buf);
            parallel[i] = buf;
        }
    }
    int mismatches = 0, total = 0;
    for (int i = 0; i < N; ++i) {
        total += int(serial[i].size());
        if (serial[i].size() != parallel[i].size()) {
            ++mismatches;
            continue;
        }
        for (size_t k = 0; k < serial[i].size(); ++k) {
            const TriangleHit &a = serial[i][k], &b = parallel[i][k];
            if (a.point != b.point || a.normal != b.normal || a.overlap != b.overlap || a.triangle != b.triangle ||
                a.feature != b.feature)
                ++mismatches;
        }
    }
    CHECK(mismatches == 0);
    CHECK(total > 1000);
}

TEST_CASE("mesh collider: empty mesh, invalid mesh, degenerate inputs") {
    const MeshCollider empty{TriMesh{}};
    std::vector<TriangleHit> hits(3);
    empty.query(Vec3::Zero(), 1.0, hits);
    CHECK(hits.empty());
    TriMesh bad;
    bad.vertices = {Vec3::Zero()};
    bad.triangles = {{0, 0, 1}};
    CHECK_THROWS_AS(MeshCollider{bad}, std::invalid_argument);
    const MeshCollider box(makeBoxMesh(Vec3(1, 1, 1)));
    box.query(Vec3(0.5, 0, 0), 0.0, hits);
    CHECK(hits.empty());
    box.query(Vec3(std::nan(""), 0, 0), 0.1, hits);
    CHECK(hits.empty());
    // Move keeps the tree usable.
    MeshCollider original(makeBoxMesh(Vec3(1, 1, 1)));
    MeshCollider moved(std::move(original));
    moved.query(Vec3(0.55, 0, 0), 0.1, hits);
    REQUIRE(hits.size() == 1);
    CHECK(std::abs(hits[0].overlap - 0.05) <= 1e-15);
    CHECK(moved.localBounds().hi.x() == 0.5);
    CHECK(moved.mesh().triangles.size() == 12);
}

TEST_CASE("Bullet: double-precision self-check") {
    // Reference: exact AABB of a sphere (a float/double mix-up returns 0.0 or 1.0, docs/bullet.md).
    std::string why;
    CHECK(bulletPrecisionSelfCheck(&why));
    CHECK(why.empty());
}
