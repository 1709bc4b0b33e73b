#pragma once
// Exact sphere–triangle contact geometry (header-only, no Bullet).
//
// The closest point from a point to a triangle follows the Voronoi-region method of
// C. Ericson, "Real-Time Collision Detection", Morgan Kaufmann 2005, §5.1.5 (ClosestPtPointTriangle):
// the point is classified into the region of vertex A, B, C, of edge AB, AC, BC or of the face using
// dot products only, and projected onto that feature. This implementation additionally reports the
// feature, projects onto the plane with the (unnormalised) cross-product normal in the face region
// (more accurate than the barycentric combination for the contact overlap), and falls back to the three
// edges for degenerate (zero-area / needle) triangles, where the region tests are ill-conditioned.
//
// Meshes are surfaces, not solids: contact is two-sided. The normal points from the surface point
// towards the sphere centre, whichever side of the triangle the centre is on. A centre exactly on the
// triangle (distance 0, or within pointTolerance() of an edge or vertex) gets the winding normal
// (b−a)×(c−a)/|…|, i.e. it is treated as contact from the front. That only happens at an overlap of
// a whole radius, far beyond any valid DEM overlap; a sphere that gets there has tunnelled anyway.
#include <cmath>
#include <cstdint>

#include "sandbox/core/types.h"

namespace rasp {

/// Feature of a triangle (vertices 0, 1, 2 = a, b, c) that holds the closest point.
enum class TriFeature : uint8_t { Face = 0, Edge01, Edge12, Edge20, Vertex0, Vertex1, Vertex2 };

inline bool isEdge(TriFeature f) { return f == TriFeature::Edge01 || f == TriFeature::Edge12 || f == TriFeature::Edge20; }
inline bool isVertex(TriFeature f) { return f >= TriFeature::Vertex0; }
/// 0 face, 1 edge, 2 vertex.
inline int featureRank(TriFeature f) { return f == TriFeature::Face ? 0 : (isEdge(f) ? 1 : 2); }

/// One sphere–triangle contact.
struct TriangleHit {
    Vec3 point = Vec3::Zero();   ///< closest point on the triangle [m]
    Vec3 normal = Vec3::UnitZ(); ///< unit, from `point` towards the sphere centre
    double overlap = 0;          ///< radius − distance [m]; > 0 for every reported contact
    int triangle = -1;           ///< triangle index in the mesh
    TriFeature feature = TriFeature::Face;
};

/// Length below which two contact points are the same point, and below which a centre counts as lying
/// on an edge/vertex [m]: 1e-12 m absolute + 1e-9 × radius relative.
inline double pointTolerance(double radius) { return 1e-12 + 1e-9 * radius; }

namespace detail {

/// Triangles whose sin(angle at a)² is below this are degenerate (needles / zero area): Ericson's
/// region tests subtract nearly equal products there (relative error ≈ 1e-16 / sin²), so the closest
/// point is taken over the three edges instead; the error of that is at most the triangle's height
/// (< 1e-6 × edge length).
constexpr double kDegenerateSin2 = 1e-12;

struct ClosestOnTriangle {
    Vec3 point;
    Vec3 cross;        ///< (b−a)×(c−a), not normalised
    double cross2;     ///< |cross|²
    TriFeature feature;
    bool degenerate;
};

inline double closestOnSegmentParam(const Vec3& p, const Vec3& a, const Vec3& b) {
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (!(len2 > 0)) return 0.0;
    const double t = (p - a).dot(ab) / len2;
    return t <= 0 ? 0.0 : (t >= 1 ? 1.0 : t);
}

inline ClosestOnTriangle closestOnDegenerate(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                             const Vec3& cross, double cross2) {
    const Vec3* v[3] = {&a, &b, &c};
    static constexpr TriFeature edgeF[3] = {TriFeature::Edge01, TriFeature::Edge12, TriFeature::Edge20};
    static constexpr TriFeature startF[3] = {TriFeature::Vertex0, TriFeature::Vertex1, TriFeature::Vertex2};
    static constexpr TriFeature endF[3] = {TriFeature::Vertex1, TriFeature::Vertex2, TriFeature::Vertex0};
    ClosestOnTriangle best{a, cross, cross2, TriFeature::Vertex0, true};
    double bestD2 = (p - a).squaredNorm();
    for (int e = 0; e < 3; ++e) {
        const Vec3& s = *v[e];
        const Vec3& t = *v[(e + 1) % 3];
        const double u = closestOnSegmentParam(p, s, t);
        const Vec3 q = s + u * (t - s);
        const double d2 = (p - q).squaredNorm();
        if (d2 < bestD2) {
            bestD2 = d2;
            best.point = q;
            best.feature = u == 0.0 ? startF[e] : (u == 1.0 ? endF[e] : edgeF[e]);
        }
    }
    return best;
}

/// Ericson §5.1.5, with feature classification.
inline ClosestOnTriangle closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a;
    const Vec3 ac = c - a;
    const Vec3 n = ab.cross(ac);
    const double n2 = n.squaredNorm();
    if (!(n2 > kDegenerateSin2 * ab.squaredNorm() * ac.squaredNorm())) return closestOnDegenerate(p, a, b, c, n, n2);

    // Vertex region A
    const Vec3 ap = p - a;
    const double d1 = ab.dot(ap);
    const double d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return {a, n, n2, TriFeature::Vertex0, false};
    // Vertex region B
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp);
    const double d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return {b, n, n2, TriFeature::Vertex1, false};
    // Edge region AB
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return {a + v * ab, n, n2, TriFeature::Edge01, false};
    }
    // Vertex region C
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp);
    const double d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return {c, n, n2, TriFeature::Vertex2, false};
    // Edge region AC
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return {a + w * ac, n, n2, TriFeature::Edge20, false};
    }
    // Edge region BC
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), n, n2, TriFeature::Edge12, false};
    }
    // Face region: orthogonal projection onto the plane.
    return {p - n * (n.dot(ap) / n2), n, n2, TriFeature::Face, false};
}

}  // namespace detail

/// Closest point on triangle (a, b, c) to p (Ericson §5.1.5). `feature` (optional) receives the feature
/// that holds it.
inline Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                                   TriFeature* feature = nullptr) {
    const detail::ClosestOnTriangle r = detail::closestOnTriangle(p, a, b, c);
    if (feature) *feature = r.feature;
    return r.point;
}

/// Contact of the sphere (centre, radius) with triangle (a, b, c). Returns true and fills `out` when
/// the sphere overlaps the triangle (distance < radius); leaves `out` untouched otherwise.
/// A degenerate (zero-area) triangle has no face and no winding normal: it reports contacts with its
/// edges only, and none when the centre lies on it (its neighbours report those).
inline bool sphereTriangleContact(const Vec3& centre, double radius, const Vec3& a, const Vec3& b, const Vec3& c,
                                  int triIndex, TriangleHit& out) {
    const detail::ClosestOnTriangle cl = detail::closestOnTriangle(centre, a, b, c);
    const Vec3 diff = centre - cl.point;
    double dist;
    Vec3 normal;
    if (cl.feature == TriFeature::Face) {
        // Distance along the plane normal: exact to rounding, independent of the in-plane position.
        const double invLen = 1.0 / std::sqrt(cl.cross2);
        const double s = cl.cross.dot(centre - a) * invLen;  // signed distance, + on the winding side
        dist = std::abs(s);
        if (!(dist < radius)) return false;
        normal = (s >= 0 ? invLen : -invLen) * cl.cross;  // s == 0: winding normal
    } else {
        const double d2 = diff.squaredNorm();
        if (!(d2 < radius * radius)) return false;
        dist = std::sqrt(d2);
        if (dist > pointTolerance(radius)) {
            normal = diff / dist;
        } else {
            if (cl.degenerate) return false;
            normal = cl.cross / std::sqrt(cl.cross2);
        }
    }
    out.point = cl.point;
    out.normal = normal;
    out.overlap = radius - dist;
    out.triangle = triIndex;
    out.feature = cl.feature;
    return true;
}

}  // namespace rasp
