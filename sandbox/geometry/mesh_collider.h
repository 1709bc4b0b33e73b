#pragma once
// Sphere–triangle-mesh contact detection in the mesh's local frame. Bullet's btBvhTriangleMeshShape
// finds the candidate triangles (bullet_mesh_collider.cpp); the contact geometry is our own exact
// double-precision code (sphere_triangle.h). No Bullet types in this header.
#include <memory>
#include <vector>

#include "sandbox/geometry/sphere_triangle.h"
#include "sandbox/geometry/tri_mesh.h"

namespace rasp {

class MeshCollider {
public:
    /// Builds the bounding-volume hierarchy over `mesh` (local frame, [m]). Throws std::invalid_argument
    /// for out-of-range indices or non-finite vertices. An empty mesh is allowed and never reports contacts.
    explicit MeshCollider(TriMesh mesh);
    ~MeshCollider();
    MeshCollider(MeshCollider&&) noexcept;
    MeshCollider& operator=(MeshCollider&&) noexcept;  ///< a moved-from collider may only be destroyed or assigned
    MeshCollider(const MeshCollider&) = delete;
    MeshCollider& operator=(const MeshCollider&) = delete;

    /// Contacts of the sphere (centre in the mesh's local frame, radius > 0) with the mesh, one per
    /// distinct contact point. `out` is cleared first; its capacity is reused, so after warm-up a query
    /// allocates nothing.
    ///
    /// Every triangle closer than `radius` gives a candidate (sphereTriangleContact). A candidate is a
    /// real contact only if its point is a local minimum of the distance to the mesh surface:
    ///  * a Face candidate (point interior to its triangle) always is;
    ///  * an Edge/Vertex candidate is dropped when its point lies (within pointTolerance(radius)) on
    ///    another candidate's triangle whose own closest point is elsewhere — that triangle is strictly
    ///    closer around the point. This removes the "ghost" edge/vertex contacts of neighbouring
    ///    triangles of a flat or convex surface (a sphere resting on triangle A near its edge gets no
    ///    second contact from the coplanar neighbour B's edge point, which is not at the same place);
    ///  * candidates at the same point (within pointTolerance) are one contact: a sphere above an edge
    ///    or vertex shared by several triangles, or on a convex ridge, gets one contact. The kept one is
    ///    the first in the order Face, Edge, Vertex, then triangle index.
    /// Distinct local minima stay separate: a sphere in a concave corner touching two faces gets two
    /// contacts. If rounding ever dropped every candidate, the deepest one is kept.
    /// Output order: Face, then Edge, then Vertex contacts, each by increasing triangle index.
    /// Thread-safe for concurrent calls on the same collider (no shared mutable state; Bullet's quantised
    /// tree is walked with its recursive traversal, which, unlike the stackless ones, writes no global).
    /// Cost: a sphere away from the triangles is rejected an order of magnitude faster than one that
    /// touches a mesh of slivers (figures: docs/performance.md, "Design decisions").
    /// A non-finite centre or a radius that is not > 0 gives no contacts.
    void query(const Vec3& centreLocal, double radius, std::vector<TriangleHit>& out) const;

    const TriMesh& mesh() const;
    /// Bounds of the mesh vertices in the local frame (no margin) [m].
    Aabb localBounds() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rasp
