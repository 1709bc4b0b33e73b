#pragma once
// Flow angles of a thrown cutting: elevation and azimuth of its velocity in a frame attached to the
// cutter (the study, section 4: velocity magnitude, elevation angle, azimuth angle).
//
// The frame has two user-given directions, `forward` and `up`; the third is left = up × forward, so
// (forward, left, up) is right-handed (x forward, y left, z up, as in a vehicle frame):
//
//   side view (left points at the reader)         plan view (up points at the reader)
//
//          up  (elevation +90°)                              left (azimuth +90°)
//           ^                                                  ^
//           |      v                                           |     v
//           |     /                                            |    /
//           |    /  elevation e                                |   /  azimuth a
//           |   /   (above the forward–left plane)             |  /   (counter-clockwise seen from up)
//           |  / e                                             | / a
//           | /__)_____________> forward                       |/__)_____________> forward (0°)
//           |                    (elevation 0°)      ±180° ----+
//           v                                        backward  |
//          down (elevation −90°)                               v right (azimuth −90°)
//
//   elevation e = atan2(v·up, |v − (v·up) up|)  ∈ [−90°, 90°]
//   azimuth   a = atan2(v·left, v·forward)       ∈ (−180°, 180°]   (straight backward is +180°, never −180°)
//
// Both angles are 0 for a zero vector (a cutting at rest has no direction; 0 is a convention, callers
// that care should filter on the speed first). The azimuth of a purely vertical vector is 0 for the same
// reason (atan2(0, 0) = 0). Angles are in degrees because the report quotes degrees.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sandbox/core/errors.h"
#include "sandbox/core/types.h"

namespace rasp {

/// Orientation of the flow frame: unit, mutually orthogonal directions in world coordinates.
/// Build it with makeFlowFrame(), which validates and normalises; the angle functions assume a valid frame.
struct FlowFrame {
    Vec3 forward = Vec3::UnitX();  ///< azimuth 0°, elevation 0° [-], unit
    Vec3 up = Vec3::UnitZ();       ///< elevation +90° [-], unit, orthogonal to forward
    /// left = up × forward: azimuth +90° [-], unit.
    Vec3 left() const { return up.cross(forward); }
};

/// Tolerance on |forward̂ · up|̂ (cosine of the angle between the normalised inputs) accepted by makeFlowFrame.
constexpr double kFlowFrameOrthogonalityTol = 1e-9;

/// Validating constructor. Normalises both directions; throws InputError if either is zero or not finite,
/// or if |forward̂ · up|̂ > 1e-9. `up` is kept as given (normalised); forward then loses its tiny component
/// along up (one Gram–Schmidt step), so the stored frame is orthonormal to rounding.
inline FlowFrame makeFlowFrame(const Vec3& forward, const Vec3& up) {
    auto describe = [](const Vec3& v) {
        std::ostringstream s;
        s.precision(17);
        s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
        return s.str();
    };
    const double nf = forward.norm();
    const double nu = up.norm();
    if (!std::isfinite(nf) || nf == 0.0)
        throw InputError("flow frame: 'forward' must be a non-zero finite vector, found " + describe(forward));
    if (!std::isfinite(nu) || nu == 0.0)
        throw InputError("flow frame: 'up' must be a non-zero finite vector, found " + describe(up));
    const Vec3 f = forward / nf;
    const Vec3 u = up / nu;
    const double c = f.dot(u);
    if (std::abs(c) > kFlowFrameOrthogonalityTol) {
        std::ostringstream s;
        s.precision(3);
        s << "flow frame: 'forward' " << describe(forward) << " and 'up' " << describe(up)
          << " must be orthogonal (|cos| <= 1e-9 after normalising), found cos = " << std::scientific << c;
        throw InputError(s.str());
    }
    FlowFrame frame;
    frame.up = u;
    frame.forward = (f - c * u).normalized();
    return frame;
}

namespace flow_angles_detail {
constexpr double kPi = 3.14159265358979323846;
inline double radToDeg(double rad) { return rad * (180.0 / kPi); }
}  // namespace flow_angles_detail

/// Elevation of v above the forward–left plane [deg], in [−90, 90]; 0 for a zero vector.
inline double elevationDeg(const Vec3& v, const FlowFrame& frame) {
    const double vUp = v.dot(frame.up);
    const double horizontal = (v - vUp * frame.up).norm();
    if (vUp == 0.0 && horizontal == 0.0) return 0.0;  // zero vector: documented convention
    // atan2 of (vertical, horizontal) rather than asin(vUp/|v|): accurate near ±90° as well.
    const double deg = flow_angles_detail::radToDeg(std::atan2(vUp, horizontal));
    return std::clamp(deg, -90.0, 90.0);  // π/2·(180/π) may round a hair beyond 90
}

/// Azimuth of v about up, from forward towards left [deg], in (−180, 180]; 0 for a zero vector or a
/// vector along ±up.
inline double azimuthDeg(const Vec3& v, const FlowFrame& frame) {
    const double x = v.dot(frame.forward);
    const double y = v.dot(frame.left());
    if (x == 0.0 && y == 0.0) return 0.0;  // no horizontal component: documented convention
    double deg = flow_angles_detail::radToDeg(std::atan2(y, x));
    // atan2 returns −π for y = −0 (or y rounding to −0) with x < 0; the range is (−180, 180].
    if (deg <= -180.0 || deg > 180.0) deg = 180.0;
    return deg;
}

}  // namespace rasp
