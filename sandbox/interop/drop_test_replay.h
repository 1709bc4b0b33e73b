#pragma once
// The drop test of sandbox/output/experiments.cpp measured on a recorded trajectory (the dropped
// sphere's position and velocity after every step, from another code) instead of a running simulation:
// the same definition, e = v'/v along the contact normal, v the velocity of the last step before the
// first contact with the plate, v' that of the first step after it.
#include <utility>
#include <string>
#include <vector>

#include "sandbox/engine/tool.h"

namespace rasp {

struct TrajectorySample {
    long long step = 0;
    Vec3 x = Vec3::Zero(), v = Vec3::Zero();
};

/// The summary.json "experiment" entries (kind drop_test): complete, restitution, impact_speed,
/// rebound_speed, contact_duration, impact_time. `plate` must be a plane tool (the contact is
/// the sphere reaching the plane, distance < radius); `initial` is the state at t = 0.
std::vector<std::pair<std::string, double>> replayDropTest(const std::vector<TrajectorySample>& samples, const Vec3& initialVelocity,
                                                           double radius, const Tool& plate, double dt);

}  // namespace rasp
