#pragma once
// Indexed triangle mesh in double precision [m], primitive generators and an STL writer.
// Winding convention: counter-clockwise seen from outside, i.e. (b−a)×(c−a) points outwards.
#include <array>
#include <string>
#include <vector>

#include "sandbox/core/types.h"

namespace rasp {

struct TriMesh {
    std::vector<Vec3> vertices;                ///< [m]
    std::vector<std::array<int, 3>> triangles;  ///< indices into `vertices`

    bool empty() const { return triangles.empty(); }
    /// Bounds of the referenced and unreferenced vertices alike (invalid Aabb when there are none).
    Aabb bounds() const;
    /// Enclosed volume by the divergence theorem, Σ a·(b×c)/6 [m³]; positive for outward normals.
    /// Only meaningful for a watertight mesh.
    double volume() const;
    /// Sum of triangle areas [m²].
    double area() const;
    /// Every undirected edge is used by exactly two triangles, once in each direction (consistently
    /// oriented closed 2-manifold edges; vertices are compared by index). Degenerate index triples
    /// (a repeated index) make it false.
    bool isWatertight() const;
    /// All indices in range and all coordinates finite.
    bool isValid() const;
    /// Unit normal (b−a)×(c−a)/|…| of triangle i (zero vector for a zero-area triangle).
    Vec3 faceNormal(int i) const;

    /// x → s·x (s > 0).
    void scale(double s);
    /// x → x + t.
    void translate(const Vec3& t);
    /// x → R·x + t. A reflection (det R < 0) also reverses every triangle so normals stay outward.
    void transform(const Mat3& R, const Vec3& t);
    /// Appends `other` (its indices are offset).
    void append(const TriMesh& other);
    /// Merges vertices with bit-identical coordinates (e.g. the same corner in two sub-meshes of a
    /// file) and drops unreferenced ones. Triangle order is kept.
    void weldIdenticalVertices();
};

/// Axis-aligned box with edge lengths `size` [m], centred at the origin: 8 vertices, 12 triangles,
/// outward normals, watertight.
TriMesh makeBoxMesh(const Vec3& size);

/// Cylinder along z, centred at the origin, radius and height [m], the circle approximated by a regular
/// polygon of `segments` (≥ 3) vertices on the radius: capped, outward normals, watertight, 4·segments
/// triangles. Volume = (segments/2)·r²·sin(2π/segments)·h.
TriMesh makeCylinderMesh(double radius, double height, int segments);

/// Binary STL (float32, little endian). Written to path + ".tmp", then renamed onto `path`.
/// Throws InputError naming the path when it cannot be written.
/// `unit` names the length unit of the coordinates in the 80-byte header ("units m").
void writeStlBinary(const TriMesh& mesh, const std::string& path, const std::string& unit = "m");

}  // namespace rasp
