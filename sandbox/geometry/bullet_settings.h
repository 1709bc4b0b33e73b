#pragma once
// A start-up check that the Bullet headers and libraries agree on double precision. No Bullet types here.
//
// Bullet's metre-sized globals (gContactBreakingThreshold, gDbvtMargin) and shape margins are not set
// anywhere: they are read by btCollisionWorld, btCollisionDispatcher, the persistent manifolds,
// btDbvtBroadphase and btConcaveShape::getAabb, none of which we call. Our only Bullet query is
// btBvhTriangleMeshShape::processAllTriangles with a box we compute, which reads neither
// (docs/bullet.md).
#include <string>

namespace rasp {

/// Builds a btSphereShape of radius 0.5e-3 at (1, 2, 3) and checks its AABB to 1e-12 m. A float/double
/// mix-up between headers and libraries links silently and returns garbage (docs/bullet.md); this
/// catches it. On failure returns false and, if `why` is given, explains.
bool bulletPrecisionSelfCheck(std::string* why = nullptr);

}  // namespace rasp
