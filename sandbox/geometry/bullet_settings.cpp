#include "sandbox/geometry/bullet_settings.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <LinearMath/btTransform.h>

#include <atomic>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

// Our geometry is double precision; float Bullet would quantise 1 µm overlaps (docs/physics.md, "Precision").
static_assert(sizeof(btScalar) == 8, "Bullet must be built and included with BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace rasp {

namespace {
std::atomic<double> gShapeMargin{0.0};
}

void configureBulletForScale(double lengthScale) {
    if (!(lengthScale > 0) || !std::isfinite(lengthScale))
        throw std::invalid_argument("configureBulletForScale: length scale must be finite and > 0");
    const double len = kBulletLengthFraction * lengthScale;
    // gContactBreakingThreshold (default 0.02 m): Bullet pads every collision object's broadphase AABB
    // by it (btCollisionWorld::updateSingleAabb) and keeps manifold points alive up to that separation.
    // Sized for metre objects it is 20 radii for a 1 mm sphere: every sphere's box overlaps hundreds of
    // others (docs/physics.md, "The software stack"). A tenth of a radius keeps the padding
    // a small fraction of the particle.
    gContactBreakingThreshold = btScalar(len);
    // gDbvtMargin (default 0.05 m): btDbvtBroadphase fattens each leaf box by it so that small motions
    // need no tree update. At 50 radii it makes all pairs overlap; at 0.1 radius a leaf is reinserted
    // only after the particle has moved a tenth of its radius, still many time steps of DEM motion.
    gDbvtMargin = btScalar(len);
    // Shape margin (Bullet's convex default CONVEX_DISTANCE_MARGIN = 0.04 m is a compile-time constant,
    // so we set it on each shape we build): Bullet inflates shapes by their margin in getAabb and in its
    // own GJK narrowphase. We use it only for broadphase padding, proportional to the particle size.
    gShapeMargin.store(len, std::memory_order_relaxed);
}

BulletScaleSettings bulletScaleSettings() {
    return {static_cast<double>(gContactBreakingThreshold), static_cast<double>(gDbvtMargin),
            gShapeMargin.load(std::memory_order_relaxed)};
}

void setBulletScaleSettings(const BulletScaleSettings& s) {
    for (double v : {s.contactBreakingThreshold, s.dbvtMargin, s.shapeMargin})
        if (!(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("setBulletScaleSettings: lengths must be finite and >= 0");
    gContactBreakingThreshold = btScalar(s.contactBreakingThreshold);
    gDbvtMargin = btScalar(s.dbvtMargin);
    gShapeMargin.store(s.shapeMargin, std::memory_order_relaxed);
}

double bulletShapeMargin() { return gShapeMargin.load(std::memory_order_relaxed); }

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
