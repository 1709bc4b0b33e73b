#include "sandbox/engine/timestep_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sandbox/core/errors.h"

namespace rasp {

TimeStepLimits computeTimeStepLimits(const Scene& s, const World& w) {
    constexpr double kPi = 3.14159265358979323846;
    TimeStepLimits lim;
    const size_t n = w.size();
    // Smallest radius per material present.
    std::vector<double> rMin(w.nMaterials, 1e300);
    for (size_t i = 0; i < n; ++i) rMin[w.material[i]] = std::min(rMin[w.material[i]], w.radius[i]);

    // Rayleigh time Δt_R = π R sqrt(ρ/G) / (0.1631 ν + 0.8766) (docs/physics.md, "Time-step limits"; Li et al. 2005).
    lim.rayleigh = 1e300;
    for (int m = 0; m < w.nMaterials; ++m) {
        if (rMin[m] >= 1e300) continue;
        const MaterialDef& mat = w.materials[m];
        const double g = mat.youngsModulus / (2 * (1 + mat.poissonRatio));
        const double tr = kPi * rMin[m] * std::sqrt(mat.density / g) / (0.1631 * mat.poissonRatio + 0.8766);
        if (tr < lim.rayleigh) {
            lim.rayleigh = tr;
            lim.rayleighWhat = mat.name + " spheres of radius " + std::to_string(rMin[m]) + " m";
        }
    }

    // Impact speed: stated, or estimated from initial speeds, tool surface speeds and the free fall
    // across the particles' vertical extent.
    double v = 0;
    if (s.time.impactSpeed) {
        v = *s.time.impactSpeed;
    } else {
        const double g = w.gravity.norm();
        double hMin = 1e300, hMax = -1e300;
        const Vec3 down = g > 0 ? Vec3(w.gravity / g) : Vec3::Zero();
        for (size_t i = 0; i < n; ++i) {
            v = std::max(v, w.v[i].norm() + w.omega[i].norm() * w.radius[i]);
            const double h = w.x[i].dot(-down);
            hMin = std::min(hMin, h);
            hMax = std::max(hMax, h);
        }
        // Lowest support: a plane tool below the particles counts as the floor.
        for (const Tool& t : w.tools) {
            v = std::max(v, toolMaxSurfaceSpeed(t));
            if (!t.collider) hMin = std::min(hMin, t.pose.origin.dot(-down));
        }
        if (n > 0 && g > 0) v = std::max(v, std::sqrt(2 * g * std::max(0.0, hMax - hMin)));
    }
    lim.impactSpeed = v;

    // Hertz contact time t_c = 2.8683 (m*²/(R* E*² V))^(1/5) for each pair that can meet, smallest spheres.
    lim.hertz = 1e300;
    for (int a = 0; a < w.nMaterials; ++a) {
        if (rMin[a] >= 1e300) continue;
        const double ra = rMin[a];
        const double ma = w.materials[a].density * 4.0 / 3.0 * kPi * ra * ra * ra;
        auto consider = [&](int b, double rEff, double mEff, const std::string& what) {
            if (!w.pairDefined[size_t(a) * w.nMaterials + b] || v <= 0) return;
            const double e = w.pair(a, b).eStar;
            const double tc = 2.8683 * std::pow(mEff * mEff / (rEff * e * e * v), 0.2);
            if (tc < lim.hertz) {
                lim.hertz = tc;
                lim.hertzWhat = what;
            }
        };
        for (int b = 0; b < w.nMaterials; ++b) {
            if (rMin[b] >= 1e300) continue;
            const double rb = rMin[b];
            const double mb = w.materials[b].density * 4.0 / 3.0 * kPi * rb * rb * rb;
            consider(b, ra * rb / (ra + rb), ma * mb / (ma + mb), w.materials[a].name + "–" + w.materials[b].name);
        }
        for (const Tool& t : w.tools)
            consider(t.material, ra, ma, w.materials[a].name + "–tool '" + t.def.name + "'");
    }
    lim.safeDt = std::min(s.time.maxRayleighFraction * lim.rayleigh, lim.hertz / s.time.minStepsPerContact);
    return lim;
}

void checkTimeStep(const Scene& s, const World& w) {
    const TimeStepLimits lim = computeTimeStepLimits(s, w);
    const double dt = s.time.dt;
    std::ostringstream m;
    m.precision(3);
    if (dt > s.time.maxRayleighFraction * lim.rayleigh) {
        m << s.file << ": time.dt = " << dt << " s is too large: the Rayleigh time of " << lim.rayleighWhat
          << " is " << lim.rayleigh << " s and dt may be at most " << s.time.maxRayleighFraction
          << " of it. Safe value: time.dt <= " << lim.safeDt << " s";
        throw InputError(m.str());
    }
    if (lim.hertz < 1e300 && dt > lim.hertz / s.time.minStepsPerContact) {
        m << s.file << ": time.dt = " << dt << " s is too large: the Hertz contact time of " << lim.hertzWhat
          << " at impact speed " << lim.impactSpeed << " m/s is " << lim.hertz << " s, resolved by only "
          << lim.hertz / dt << " steps (need " << s.time.minStepsPerContact << "). Safe value: time.dt <= "
          << lim.safeDt << " s" << (s.time.impactSpeed ? "" : " (or state time.impact_speed if impacts are slower than this estimate)");
        throw InputError(m.str());
    }
}

}  // namespace rasp
