#include "sandbox/interop/liggghts_restitution.h"

#include <cmath>

#include "contact_models/restitution_calibration.h"

namespace rasp {

double liggghtsRestitutionFor(double e) {
    if (e >= 1.0) return 1.0;  // no damping in either code
    constexpr double kPi = 3.14159265358979323846;
    // β < 0 for e < 1 (the dashpot opposes the approach), so ln e_L < 0 and e_L < 1.
    const double beta = dampingBetaForRestitution(e);
    return std::exp(kPi * beta / std::sqrt(1.0 - beta * beta));
}

}  // namespace rasp
