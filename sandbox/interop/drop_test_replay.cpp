#include "sandbox/interop/drop_test_replay.h"

namespace rasp {

std::vector<std::pair<std::string, double>> replayDropTest(const std::vector<TrajectorySample>& samples, const Vec3& initialVelocity,
                                                           double radius, const Tool& plate, double dt) {
    Vec3 vPrev = initialVelocity, normal = Vec3::Zero();
    int phase = 0;
    double vIn = 0, vOut = 0, tStart = 0, tEnd = 0;
    for (const TrajectorySample& s : samples) {
        const double t = double(s.step) * dt;
        const ToolPose p = toolPoseAt(plate, t);
        const Vec3 n = p.rotation * plate.planeNormalLocal;
        // touching = overlapping the plane after the step's drift, as the engine's contact list says
        const bool touching = (s.x - p.origin).dot(n) < radius;
        if (phase == 0 && touching) {
            normal = n;
            vIn = -vPrev.dot(n);
            tStart = t - dt;
            phase = 1;
        } else if (phase == 1 && !touching) {
            vOut = s.v.dot(normal);
            tEnd = t;
            phase = 2;
            break;
        }
        vPrev = s.v;
    }
    if (phase < 2) return {{"complete", 0}};
    return {{"complete", 1},         {"restitution", vOut / vIn},       {"impact_speed", vIn},
            {"rebound_speed", vOut}, {"contact_duration", tEnd - tStart}, {"impact_time", tStart}};
}

}  // namespace rasp
