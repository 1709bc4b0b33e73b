#include <BulletCollision/BroadphaseCollision/btQuantizedBvh.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btOptimizedBvh.h>
#include <BulletCollision/CollisionShapes/btTriangleCallback.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>

#include "sandbox/geometry/mesh_collider.h"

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
    const size_t n = hits.size();
    const double tol2 = tol * tol;
    // Per-call scratch on the stack; the heap only for unusually many candidates (very fine meshes).
    constexpr size_t kSmall = 128;
    std::array<uint32_t, kSmall> smallOrder;
    std::array<unsigned char, kSmall> smallFlags;
    std::vector<uint32_t> bigOrder;
    std::vector<unsigned char> bigFlags;
    uint32_t* byDepth = smallOrder.data();
    unsigned char* dominated = smallFlags.data();
    if (n > kSmall) {
        bigOrder.resize(n);
        bigFlags.resize(n);
        byDepth = bigOrder.data();
        dominated = bigFlags.data();
    }
    // Deepest first: a dominating triangle is strictly closer than the point it dominates, so for each
    // candidate only the deeper ones need testing, nearest first (usually the first test decides).
    for (size_t i = 0; i < n; ++i) byDepth[i] = static_cast<uint32_t>(i);
    std::sort(byDepth, byDepth + n, [&](uint32_t a, uint32_t b) {
        if (hits[a].overlap != hits[b].overlap) return hits[a].overlap > hits[b].overlap;
        return hitOrder(hits[a], hits[b]);
    });
    bool anyKept = false;
    for (size_t ii = 0; ii < n; ++ii) {
        const TriangleHit& hi = hits[byDepth[ii]];
        bool dom = false;
        // A face point is interior to its own triangle, hence a local minimum: always kept (only
        // coincident duplicates are merged below).
        if (hi.feature != TriFeature::Face) {
            for (size_t jj = 0; jj < n && !dom; ++jj) {
                const TriangleHit& hj = hits[byDepth[jj]];
                if (hj.overlap < hi.overlap - tol) break;  // cannot be closer
                if (jj == ii || (hi.point - hj.point).squaredNorm() <= tol2) continue;
                dom = onTriangle(hi.point, mesh, hj.triangle, tol);
            }
        }
        dominated[byDepth[ii]] = dom;
        anyKept |= !dom;
    }
    if (!anyKept) dominated[byDepth[0]] = 0;  // rounding safety net: the deepest is always a contact
    // Compact the survivors in output order (Face, Edge, Vertex; triangle index), merging coincident
    // points into the first of them.
    size_t kept = 0;
    for (size_t i = 0; i < n; ++i) {
        if (dominated[i]) continue;
        hits[kept++] = hits[i];
    }
    hits.resize(kept);
    std::sort(hits.begin(), hits.end(), hitOrder);
    kept = 0;
    for (size_t i = 0; i < hits.size(); ++i) {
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
    // Declaration order = reverse destruction order: the shape refers to the tree and the arrays, the
    // arrays to the mesh.
    std::unique_ptr<btTriangleIndexVertexArray> arrays;
    std::unique_ptr<btOptimizedBvh> bvh;  // ours: the shape does not own a tree given by setOptimizedBvh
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
    const Aabb& box = impl_->bounds;
    impl_->arrays->setPremadeAabb(toBt(box.lo), toBt(box.hi));

    // Quantised AABB tree (16-bit boxes rounded outwards, so candidate sets are conservative; the exact
    // test decides). We fill the leaves ourselves instead of btOptimizedBvh::build, which pads the
    // quantisation range by 1 m and every triangle box thinner than 2 mm to 2 mm (metre-sized
    // constants: on a fine tool mesh they tripled the candidates per 1 mm sphere). Here the range is
    // the mesh box plus 1 % and each leaf is its triangle's exact box, rounded outwards by at most
    // one quantum (range / 65533).
    impl_->bvh.reset(new btOptimizedBvh());
    btOptimizedBvh& bvh = *impl_->bvh;
    const double margin = 0.01 * (box.hi - box.lo).maxCoeff() + 1e-9;
    bvh.setQuantizationValues(toBt(box.lo), toBt(box.hi), btScalar(margin));
    auto& leaves = bvh.getLeafNodeArray();
    leaves.resize(static_cast<int>(nTri));
    for (size_t t = 0; t < nTri; ++t) {
        const auto& tri = m.triangles[t];
        const Vec3& a = m.vertices[tri[0]];
        const Vec3& b = m.vertices[tri[1]];
        const Vec3& c = m.vertices[tri[2]];
        btQuantizedBvhNode& node = leaves[static_cast<int>(t)];
        bvh.quantize(node.m_quantizedAabbMin, toBt(a.cwiseMin(b).cwiseMin(c)), 0);
        bvh.quantize(node.m_quantizedAabbMax, toBt(a.cwiseMax(b).cwiseMax(c)), 1);
        const int part = static_cast<int>(t / kPartTriangles);
        const int index = static_cast<int>(t % kPartTriangles);
        node.m_escapeIndexOrTriangleIndex = (part << (31 - MAX_NUM_PARTS_IN_BITS)) | index;
    }
    bvh.buildInternal();
    // The stackless traversals update a global statistics counter (maxIterations) on every query, a data
    // race under OpenMP; the recursive traversal of the quantised tree touches only its arguments.
    bvh.setTraversalMode(btQuantizedBvh::TRAVERSAL_RECURSIVE);

    impl_->shape = std::make_unique<btBvhTriangleMeshShape>(impl_->arrays.get(), /*useQuantizedAabbCompression=*/true,
                                                            /*buildBvh=*/false);
    impl_->shape->setOptimizedBvh(impl_->bvh.get());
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
