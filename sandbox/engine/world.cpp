#include "sandbox/engine/world.h"

#include "contact_models/restitution_calibration.h"

#include <algorithm>
#include <cmath>

namespace rasp {

Vec3 Clump::omega() const { return inertiaWorldInverse() * angularMomentum; }

Mat3 Clump::inertiaWorldInverse() const {
    const Mat3 r = q.toRotationMatrix();
    return r * inertiaBody.inverse() * r.transpose();
}

double World::maxRadius() const {
    double r = 0;
    for (double ri : radius) r = std::max(r, ri);
    return r;
}

PairCoeffs makePairCoeffs(const MaterialDef& a, const MaterialDef& b, const PairDef& p) {
    PairCoeffs c;
    // docs/physics.md, "Hertz–Mindlin equations"
    c.eStar = 1.0 / ((1 - a.poissonRatio * a.poissonRatio) / a.youngsModulus +
                     (1 - b.poissonRatio * b.poissonRatio) / b.youngsModulus);
    c.gStar = 1.0 / (2 * (2 - a.poissonRatio) * (1 + a.poissonRatio) / a.youngsModulus +
                     2 * (2 - b.poissonRatio) * (1 + b.poissonRatio) / b.youngsModulus);
    c.beta = dampingBetaForRestitution(p.restitution);  // for the clamped normal force; 0 for e = 1
    c.dampFactor = -2.0 * std::sqrt(5.0 / 6.0) * c.beta;
    c.tangentDampRatio = std::sqrt(4.0 * c.gStar / c.eStar);  // S_t/S_n = 8G*/(2E*)
    c.friction = p.friction;
    c.rollingFriction = p.rollingFriction;
    c.restitution = p.restitution;
    c.yieldVelocity = p.yieldVelocity;  // restitution_law.h; 0 = constant e
    c.kineticFriction = p.kineticFriction ? *p.kineticFriction : p.friction;  // hertz_mindlin.h slip weakening
    c.invWeakeningDistance = p.kineticFriction ? 1.0 / p.weakeningDistance : 0.0;
    c.cohesionEnergyDensity = p.cohesionEnergyDensity;
    c.tangentialStiffnessRatio = p.tangentialStiffnessRatio;  // 0: Mindlin's, hertz_mindlin.h stiffness()
    return c;
}

}  // namespace rasp
