#include "sandbox/diagnose/plausibility.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHamaker = 1e-19;        // [J]
constexpr double kContactCutoff = 0.165e-9;  // [m]
constexpr double kWaterTension = 0.072;   // [N/m]

Plausibility within(double v, double lo, double hi, const std::string& what, const std::string& source) {
    Plausibility p;
    p.status = v >= lo && v <= hi ? Plausibility::Status::Plausible : Plausibility::Status::Implausible;
    char b[256];
    std::snprintf(b, sizeof b, "%s = %.4g, plausible in [%.3g, %.3g]", what.c_str(), v, lo, hi);
    p.criterion = std::string(b) + " (" + source + ")";
    p.values["value"] = v;
    p.values["plausible_range"] = Json::array({lo, hi});
    return p;
}

}  // namespace

Plausibility cohesionPlausibility(double pullN, double weightN, double radius) {
    const double vdw = kHamaker * radius / (6 * kContactCutoff * kContactCutoff);
    const double meniscus = 4 * kPi * kWaterTension * radius;
    const double fMax = std::max(vdw, meniscus);
    Plausibility p;
    p.status = pullN <= fMax ? Plausibility::Status::Plausible : Plausibility::Status::Implausible;
    char b[400];
    std::snprintf(b, sizeof b,
                  "Bond number F_c/W = %.3g per contact (radius %.3g m); the largest adhesion of dry or humid lab "
                  "surfaces of that radius gives %.3g (smooth van der Waals %.3g N, water meniscus %.3g N; "
                  "Israelachvili 2011, 13.6 and 17.7)",
                  pullN / weightN, radius, fMax / weightN, vdw, meniscus);
    p.criterion = b;
    p.values["bond_number"] = pullN / weightN;
    p.values["bond_number_max"] = fMax / weightN;
    p.values["pull_per_contact_n"] = pullN;
    p.values["weight_per_contact_n"] = weightN;
    return p;
}

Plausibility frictionPlausibility(double mu) {
    return within(mu, 0.05, 1.0, "friction coefficient", "dry engineering solids in air, Bowden & Tabor 1950");
}

Plausibility rollingPlausibility(double muR) {
    return within(muR, 0.0, 0.1, "rolling friction coefficient", "millimetre particles on a flat, Ai et al. 2011");
}

Plausibility restitutionPlausibility(double e) {
    return within(e, 1e-9, 1.0, "restitution", "a passive impact cannot gain energy");
}

Plausibility stiffnessRatioPlausibility(double ratio) {
    return within(ratio, 0.5, 1.2, "k_t/k_n", "Mindlin 1949: 2(1-nu)/(2-nu) in [2/3, 1], widened for dissimilar and rough surfaces");
}

Plausibility dragPlausibility(double scale, double airDensity) {
    Plausibility p = within(scale * airDensity, 0.7, 1.4, "effective air density [kg/m^3]",
                            "a lab between sea level and 3000 m, U.S. Standard Atmosphere 1976 +-15 K");
    p.values["drag_coefficient_scale"] = scale;
    return p;
}

Plausibility standardPlausibility(const std::string& cause, const std::vector<ReportedValue>& values) {
    auto value = [&](const std::string& name) {
        for (const ReportedValue& v : values)
            if (v.name == name) return v.value;
        return std::numeric_limits<double>::quiet_NaN();
    };
    if (cause == "friction_offset") return frictionPlausibility(value("friction"));
    if (cause == "kinetic_friction") return frictionPlausibility(value("kinetic_friction"));
    if (cause == "rolling_resistance") return rollingPlausibility(value("rolling_friction"));
    if (cause == "restitution_offset" || cause == "velocity_dependent_restitution")
        return restitutionPlausibility(value("restitution"));
    if (cause == "air_drag") return dragPlausibility(value("drag_coefficient_scale"), value("fluid_density"));
    if (cause == "tangential_stiffness") return stiffnessRatioPlausibility(value("tangential_stiffness_ratio"));
    Plausibility p;
    p.criterion = "no plausibility test for cause " + cause + " in this kind";
    return p;
}

}  // namespace rasp
