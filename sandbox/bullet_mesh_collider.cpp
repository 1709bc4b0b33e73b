#include <BulletCollision/BroadphaseCollision/btQuantizedBvh.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btOptimizedBvh.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "sandbox/bullet_settings.h"
#include "sandbox/mesh_collider.h"

static_assert(sizeof(btScalar) == 8, "Bullet must be built and included with BT_USE_DOUBLE_PRECISION (bullet-float64)");
// Bullet reads our arrays in place: Vec3 must be three packed doubles, a triangle three packed ints.
static_assert(sizeof(rasp::Vec3) == 3 * sizeof(double), "Vec3 layout");
static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(int), "triangle layout");

namespace rasp {

namespace {

// A quantised BVH node stores the triangle index in 31 − MAX_NUM_PARTS_IN_BITS = 21 bits, so large
// meshes are split into parts (the part id has 10 bits: up to 1024 × 2^20 triangles).
constexpr int kPartTriangles = 1 << 20;
constexpr int kMaxParts = 1 << MAX_NUM_PARTS_IN_BITS;

btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

/// Runs the exact sphere–triangle test on each candidate Bullet reports and appends contacts to `out`.
class HitCollector final : public btTriangleCallback {
public:
    HitCollector(const TriMesh& mesh, const Vec3& c, double r, std::vector<TriangleHit>& out)
        : mesh_(mesh), c_(c), r_(r), out_(out) {}
    void processTriangle(btVector3* /*triangle*/, int partId, int triangleIndex) override {
        // Our own double vertices (Bullet's copies are identical: mesh scaling is 1); the global index
        // comes from the part layout set up in the constructor.
        const int tri = partId * kPartTriangles + triangleIndex;
        const auto& t = mesh_.triangles[static_cast<size_t>(tri)];
        TriangleHit h;
        if (sphereTriangleContact(c_, r_, mesh_.vertices[t[0]], mesh_.vertices[t[1]], mesh_.vertices[t[2]], tri, h))
            out_.push_back(h);
    }

private:
    const TriMesh& mesh_;
    const Vec3 c_;
    const double r_;
    std::vector<TriangleHit>& out_;
};

bool hitOrder(const TriangleHit& a, const TriangleHit& b) {
    const int ra = featureRank(a.feature), rb = featureRank(b.feature);
    if (ra != rb) return ra < rb;
    if (a.triangle != b.triangle) return a.triangle < b.triangle;
    return a.feature < b.feature;
}

/// True when p lies within tol of triangle t.
bool onTriangle(const Vec3& p, const TriMesh& m, int tri, double tol) {
    const auto& t = m.triangles[static_cast<size_t>(tri)];
    const Vec3& a = m.vertices[t[0]];
    const Vec3& b = m.vertices[t[1]];
    const Vec3& c = m.vertices[t[2]];
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c) - Vec3::Constant(tol);
    const Vec3 hi = a.cwiseMax(b).cwiseMax(c) + Vec3::Constant(tol);
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) return false;
    return (closestPointOnTriangle(p, a, b, c) - p).squaredNorm() <= tol * tol;
}

/// Reduces candidates to one contact per local minimum of the distance (see MeshCollider::query).
void reduceContacts(const TriMesh& mesh, double tol, std::vector<TriangleHit>& hits) {
    std::sort(hits.begin(), hits.end(), hitOrder);
    const size_t n = hits.size();
    const double tol2 = tol * tol;
    std::array<unsigned char, 128> smallFlags;
    std::vector<unsigned char> bigFlags;  // only for unusually many candidates (very fine meshes)
    unsigned char* dominated = smallFlags.data();
    if (n > smallFlags.size()) {
        bigFlags.resize(n);
        dominated = bigFlags.data();
    }
    bool anyKept = false;
    for (size_t i = 0; i < n; ++i) {
        dominated[i] = 0;
        for (size_t j = 0; j < n && !dominated[i]; ++j) {
            if (j == i || (hits[i].point - hits[j].point).squaredNorm() <= tol2) continue;
            if (onTriangle(hits[i].point, mesh, hits[j].triangle, tol)) dominated[i] = 1;
        }
        anyKept |= !dominated[i];
    }
    if (!anyKept) {  // rounding safety net: the deepest candidate is always a real contact
        size_t best = 0;
        for (size_t i = 1; i < n; ++i)
            if (hits[i].overlap > hits[best].overlap) best = i;
        dominated[best] = 0;
    }
    size_t kept = 0;
    for (size_t i = 0; i < n; ++i) {
        if (dominated[i]) continue;
        bool same = false;
        for (size_t k = 0; k < kept && !same; ++k) same = (hits[k].point - hits[i].point).squaredNorm() <= tol2;
        if (!same) hits[kept++] = hits[i];
    }
    hits.resize(kept);
}

}  // namespace

struct MeshCollider::Impl {
    TriMesh mesh;
    Aabb bounds;
    // Declaration order = reverse destruction order: the shape refers to the arrays, which refer to mesh.
    std::unique_ptr<btTriangleIndexVertexArray> arrays;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
};

MeshCollider::MeshCollider(TriMesh mesh) : impl_(std::make_unique<Impl>()) {
    if (!mesh.isValid()) throw std::invalid_argument("MeshCollider: mesh has out-of-range indices or non-finite vertices");
    const size_t nTri = mesh.triangles.size();
    if (nTri > static_cast<size_t>(kPartTriangles) * kMaxParts)
        throw std::invalid_argument("MeshCollider: too many triangles");
    impl_->mesh = std::move(mesh);
    impl_->bounds = impl_->mesh.bounds();
    if (nTri == 0) return;

    const TriMesh& m = impl_->mesh;
    impl_->arrays = std::make_unique<btTriangleIndexVertexArray>();
    for (size_t start = 0; start < nTri; start += kPartTriangles) {
        btIndexedMesh part;
        part.m_numTriangles = static_cast<int>(std::min<size_t>(kPartTriangles, nTri - start));
        part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(m.triangles[start].data());
        part.m_triangleIndexStride = static_cast<int>(sizeof(std::array<int, 3>));
        part.m_numVertices = static_cast<int>(m.vertices.size());
        part.m_vertexBase = reinterpret_cast<const unsigned char*>(m.vertices.data()->data());
        part.m_vertexStride = static_cast<int>(sizeof(Vec3));
        part.m_indexType = PHY_INTEGER;
        part.m_vertexType = PHY_DOUBLE;
        impl_->arrays->addIndexedMesh(part, PHY_INTEGER);
    }
    // Quantised AABB tree (16-bit boxes, rounded outwards, so candidate sets are conservative: the
    // exact test decides). Bullet's build pads the quantisation range by 1 m and thin triangle boxes
    // to 2 mm (metre-sized constants); both only add candidates, never lose one.
    impl_->shape = std::make_unique<btBvhTriangleMeshShape>(impl_->arrays.get(), /*useQuantizedAabbCompression=*/true,
                                                            /*buildBvh=*/true);
    impl_->shape->setMargin(btScalar(bulletShapeMargin()));
    // The stackless traversals update a global statistics counter (maxIterations) on every query, a data
    // race under OpenMP; the recursive traversal of the quantised tree touches only its arguments.
    impl_->shape->getOptimizedBvh()->setTraversalMode(btQuantizedBvh::TRAVERSAL_RECURSIVE);
}

MeshCollider::~MeshCollider() = default;
MeshCollider::MeshCollider(MeshCollider&&) noexcept = default;
MeshCollider& MeshCollider::operator=(MeshCollider&&) noexcept = default;

const TriMesh& MeshCollider::mesh() const { return impl_->mesh; }
Aabb MeshCollider::localBounds() const { return impl_->bounds; }

void MeshCollider::query(const Vec3& c, double radius, std::vector<TriangleHit>& out) const {
    out.clear();
    if (!impl_->shape || !(radius > 0) || !c.allFinite() || !std::isfinite(radius)) return;
    const double tol = pointTolerance(radius);
    const double reach = radius + tol;
    const Aabb& b = impl_->bounds;
    if ((c.array() + reach < b.lo.array()).any() || (c.array() - reach > b.hi.array()).any()) return;
    HitCollector collector(impl_->mesh, c, radius, out);
    const Vec3 ext = Vec3::Constant(reach);
    impl_->shape->processAllTriangles(&collector, toBt(c - ext), toBt(c + ext));
    if (out.size() > 1) reduceContacts(impl_->mesh, tol, out);
}

}  // namespace rasp
