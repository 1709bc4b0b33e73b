#include "sandbox/geometry/bullet_settings.h"

#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <LinearMath/btTransform.h>

#include <cmath>
#include <sstream>

// Our geometry is double precision and Bullet reads our vertex arrays as doubles (PHY_DOUBLE,
// bullet_mesh_collider.cpp); a float btScalar would round the BVH query boxes to about 4 nm at 70 mm
// from the origin and could drop a triangle at the edge of a sphere's reach.
static_assert(sizeof(btScalar) == 8, "Bullet must be built and included with BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace rasp {

bool bulletPrecisionSelfCheck(std::string* why) {
    const double r = 0.5e-3;
    const btVector3 centre(1, 2, 3);
    btSphereShape sphere(static_cast<btScalar>(r));
    btTransform tr;
    tr.setIdentity();
    tr.setOrigin(centre);
    btVector3 lo, hi;
    sphere.getAabb(tr, lo, hi);
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
        const double c = static_cast<double>(centre[k]);
        if (!(std::abs(static_cast<double>(lo[k]) - (c - r)) <= 1e-12) ||
            !(std::abs(static_cast<double>(hi[k]) - (c + r)) <= 1e-12))
            ok = false;
    }
    if (!ok && why) {
        std::ostringstream s;
        s.precision(17);
        s << "Bullet precision self-check failed: AABB of a sphere r=0.5e-3 at (1,2,3) came back as [" << lo[0] << ","
          << lo[1] << "," << lo[2] << "]..[" << hi[0] << "," << hi[1] << "," << hi[2]
          << "], expected [0.9995,1.9995,2.9995]..[1.0005,2.0005,3.0005]: the Bullet headers and libraries disagree on "
             "BT_USE_DOUBLE_PRECISION (link the *-float64 libraries via pkg-config bullet-float64)";
        *why = s.str();
    }
    return ok;
}

}  // namespace rasp
