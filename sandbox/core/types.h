#pragma once
// Basic math types. Everything is double precision and SI units (m, s, kg, N, rad) unless a name says
// otherwise (_mm, _deg, rpm).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace rasp {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Axis-aligned box [m].
struct Aabb {
    Vec3 lo = Vec3::Constant(1e300);
    Vec3 hi = Vec3::Constant(-1e300);
    void extend(const Vec3& p) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    bool valid() const { return (lo.array() <= hi.array()).all(); }
};

}  // namespace rasp

namespace rasp {
/// Loops over fewer items than this run on one thread: an OpenMP region costs microseconds (more when
/// the other core is busy), which dominates a step of a few particles.
constexpr int kParallelMin = 2048;
}  // namespace rasp
