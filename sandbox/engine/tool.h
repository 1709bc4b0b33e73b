#pragma once
// A kinematic tool: a rigid body whose motion is prescribed (rotation at rpm about an axis, translation
// at a velocity, each with start/stop times and a limit). Its pose is an analytic function of time, so a
// resumed run reproduces it exactly from t alone. Particles push on it; the reaction is logged.
#include <memory>
#include <string>

#include "sandbox/scene/scene.h"
#include "sandbox/core/types.h"

namespace rasp {

class MeshCollider;

/// Pose of a tool at one instant: world = rotation · local + origin.
struct ToolPose {
    Mat3 rotation = Mat3::Identity();
    Vec3 origin = Vec3::Zero();       ///< tool origin, world [m]
    Vec3 velocity = Vec3::Zero();     ///< translation velocity [m/s]
    Vec3 omega = Vec3::Zero();        ///< angular velocity, world [rad/s]
    Vec3 axisPoint = Vec3::Zero();    ///< current point on the rotation axis (moves with translation) [m]
    double angle = 0;                 ///< rotation angle turned so far [rad]
    double travel = 0;                ///< distance translated so far [m]
    /// Velocity of the tool's material point at world position p: v + ω × (p − axis point).
    Vec3 surfaceVelocity(const Vec3& p) const { return velocity + omega.cross(p - axisPoint); }
};

struct Tool {
    ToolDef def;
    int material = 0;
    std::shared_ptr<MeshCollider> collider;  ///< null for the analytic plane
    Vec3 planeNormalLocal = Vec3::UnitZ();   ///< plane: normal in the tool's local frame
    Mat3 initialRotation = Mat3::Identity();
    ToolPose pose;                           ///< at the current simulation time
    // Reaction load of the current step (force and torque particles exert on the tool; torque about
    // pose.axisPoint for rotating tools, about the tool origin otherwise) [N], [N·m]
    Vec3 force = Vec3::Zero();
    Vec3 torque = Vec3::Zero();
    /// Swept envelope of a rotating mesh tool: the cylinder about its rotation axis (through
    /// pose.axisPoint, world direction `envelopeAxis`) that contains the mesh at every angle. It does not
    /// change as the tool turns or translates, so it bounds the tool far tighter than the world box of
    /// the rotated mesh: the force loop skips particles outside it, and carving uses it.
    bool hasEnvelope = false;
    Vec3 envelopeAxis = Vec3::UnitZ();
    double envelopeRadius = 0;                        ///< [m]
    double envelopeAxialMin = 0, envelopeAxialMax = 0;  ///< along the axis from pose.axisPoint [m]
    /// Whether a sphere (centre c, radius r) can reach the envelope.
    bool nearEnvelope(const Vec3& c, double r) const {
        const Vec3 d = c - pose.axisPoint;
        const double a = d.dot(envelopeAxis);
        if (a < envelopeAxialMin - r || a > envelopeAxialMax + r) return false;
        const double rr = envelopeRadius + r;
        return d.squaredNorm() - a * a < rr * rr;
    }
    /// Moment reference point for the load.
    Vec3 momentPoint() const { return def.rotation.enabled ? pose.axisPoint : pose.origin; }
};

/// Pose of the tool at time t [s] from its definition (exact, not integrated).
ToolPose toolPoseAt(const Tool& tool, double t);

/// Maximum surface speed the tool reaches [m/s] (for the time-step check), over its mesh/box extent.
double toolMaxSurfaceSpeed(const Tool& tool);

}  // namespace rasp
