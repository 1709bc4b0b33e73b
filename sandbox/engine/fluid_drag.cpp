#include "sandbox/engine/fluid_drag.h"

#include <cmath>

namespace rasp {

double schillerNaumannCd(double re) {
    if (re > 1000.0) return 0.44;
    return 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687));
}

Vec3 sphereDragForce(const FluidDef& f, double r, const Vec3& v) {
    const double speed = v.norm();
    if (speed <= 0) return Vec3::Zero();
    const double re = f.density * speed * 2.0 * r / f.viscosity;
    const double cd = f.dragCoefficientScale * schillerNaumannCd(re);
    constexpr double kPi = 3.14159265358979323846;
    return (-0.5 * f.density * cd * kPi * r * r * speed) * v;  // ½ ρ C_d A |u−v|(u−v), u = 0
}

}  // namespace rasp
