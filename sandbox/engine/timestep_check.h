#pragma once
#include <string>

#include "sandbox/scene/scene.h"
#include "sandbox/engine/world.h"

namespace rasp {

/// The limits that bound dt for this world (docs/physics.md, "Time-step limits").
struct TimeStepLimits {
    double rayleigh = 0;      ///< smallest Rayleigh time Δt_R [s]
    double hertz = 0;         ///< smallest Hertz contact time t_c at the impact speed [s]
    double impactSpeed = 0;   ///< speed used for t_c [m/s]
    double safeDt = 0;        ///< min(fraction · Δt_R, t_c / steps) [s]
    std::string rayleighWhat, hertzWhat;  ///< which material / pair sets each limit
};

TimeStepLimits computeTimeStepLimits(const Scene& scene, const World& world);

/// Throws InputError naming the safe value if scene.time.dt is too large.
void checkTimeStep(const Scene& scene, const World& world);

}  // namespace rasp
