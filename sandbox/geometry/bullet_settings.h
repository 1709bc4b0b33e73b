#pragma once
// The one place where Bullet's metre-sized constants are adapted to the particle size, plus a start-up
// check that the Bullet headers and libraries agree on double precision. No Bullet types here.
#include <string>

namespace rasp {

/// Sets Bullet's absolute length globals for particles of characteristic size `lengthScale` [m]
/// (pass the smallest particle radius): gContactBreakingThreshold, gDbvtMargin and the collision
/// margin given to our Bullet shapes (bulletShapeMargin()), each = kBulletLengthFraction × lengthScale.
/// Call once at start-up, before shapes are built and before any thread queries Bullet (these are
/// process globals). Throws std::invalid_argument unless lengthScale is finite and > 0.
void configureBulletForScale(double lengthScale);

constexpr double kBulletLengthFraction = 0.1;

/// Values currently in effect (read back from Bullet's globals) [m].
struct BulletScaleSettings {
    double contactBreakingThreshold;
    double dbvtMargin;
    double shapeMargin;
};
BulletScaleSettings bulletScaleSettings();
/// Sets the three values directly (e.g. to restore what bulletScaleSettings() returned). Same threading
/// rule as configureBulletForScale. Throws std::invalid_argument for negative or non-finite values.
void setBulletScaleSettings(const BulletScaleSettings& s);

/// Collision margin for the Bullet shapes we build [m] (0 until configureBulletForScale is called,
/// Bullet's own default for triangle-mesh shapes). Only pads broadphase boxes: our narrowphase is
/// exact and never uses it as geometry.
double bulletShapeMargin();

/// Builds a btSphereShape of radius 0.5e-3 at (1, 2, 3) and checks its AABB to 1e-12 m. A float/double
/// mix-up between headers and libraries links silently and returns garbage (docs/physics.md, "The software stack");
/// this catches it. On failure returns false and, if `why` is given, explains.
bool bulletPrecisionSelfCheck(std::string* why = nullptr);

}  // namespace rasp
