#include "sandbox/engine/tool.h"

#include <algorithm>
#include <cmath>

#include "sandbox/geometry/mesh_collider.h"

namespace rasp {

namespace {
constexpr double kPi = 3.14159265358979323846;

/// Time spent moving by t, for a motion active in [start, stop).
double activeTime(double t, double start, double stop) {
    return std::clamp(t, start, std::max(start, stop)) - start;
}
}  // namespace

ToolPose toolPoseAt(const Tool& tool, double t) {
    const ToolDef& d = tool.def;
    ToolPose p;
    Vec3 shift = Vec3::Zero();
    if (d.translation.enabled) {
        const double speed = d.translation.velocity.norm();
        double travel = speed * activeTime(t, d.translation.start, d.translation.stop);
        bool moving = t >= d.translation.start && t < d.translation.stop;
        if (travel >= d.translation.maxTravel) {
            travel = d.translation.maxTravel;
            moving = false;
        }
        if (speed > 0) shift = d.translation.velocity * (travel / speed);
        p.travel = travel;
        if (moving) p.velocity = d.translation.velocity;
    }
    Mat3 rot = Mat3::Identity();
    p.axisPoint = (d.rotation.enabled ? d.rotation.center : d.position) + shift;
    if (d.rotation.enabled) {
        const double w = d.rotation.rpm * 2.0 * kPi / 60.0;  // rpm → rad/s
        double angle = w * activeTime(t, d.rotation.start, d.rotation.stop);
        bool moving = t >= d.rotation.start && t < d.rotation.stop;
        const double maxAngle = d.rotation.maxAngleDeg * kPi / 180.0;
        if (std::abs(angle) >= maxAngle) {
            angle = std::copysign(maxAngle, angle);
            moving = false;
        }
        rot = Eigen::AngleAxisd(angle, d.rotation.axis).toRotationMatrix();
        p.angle = angle;
        if (moving) p.omega = w * d.rotation.axis;
    }
    // world(x_local) = rot · (R0 x_local + position − center) + center + shift
    p.rotation = rot * tool.initialRotation;
    const Vec3 center = d.rotation.enabled ? d.rotation.center : d.position;
    p.origin = rot * (d.position - center) + center + shift;
    return p;
}

double toolMaxSurfaceSpeed(const Tool& tool) {
    const ToolDef& d = tool.def;
    double v = d.translation.enabled ? d.translation.velocity.norm() : 0.0;
    if (d.rotation.enabled && tool.collider) {
        // Farthest mesh vertex from the rotation axis, at t = 0.
        const ToolPose p0 = toolPoseAt(tool, 0.0);
        double rMax = 0;
        for (const Vec3& xl : tool.collider->mesh().vertices) {
            const Vec3 x = p0.rotation * xl + p0.origin - p0.axisPoint;
            rMax = std::max(rMax, (x - x.dot(d.rotation.axis) * d.rotation.axis).norm());
        }
        v += std::abs(d.rotation.rpm) * 2.0 * kPi / 60.0 * rMax;
    }
    return v;
}

}  // namespace rasp
