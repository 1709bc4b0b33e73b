#include "contact_models/restitution_law.h"

#include <algorithm>
#include <cmath>

namespace rasp {

double thorntonRestitution(double v, double vy) {
    if (!(v > vy)) return 1.0;
    const double r = vy / v;  // Thornton (1997) eq. 41 in terms of V_y/V_i
    const double a = std::sqrt(6.0 * std::sqrt(3.0) / 5.0);
    const double b = std::sqrt(1.0 - r * r / 6.0);
    const double c = std::pow(r / (r + 2.0 * std::sqrt(6.0 / 5.0 - r * r / 5.0)), 0.25);
    return a * b * c;
}

}  // namespace rasp
