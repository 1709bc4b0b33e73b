#include "render/camera/camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Largest image side: Mesa's maximum viewport and renderbuffer size (GL_MAX_VIEWPORT_DIMS on llvmpipe).
constexpr int kMaxImageSide = 16384;
/// Sine of the smallest angle allowed between `up` and the view direction.
constexpr double kMinUpSine = 1e-6;
/// Shortest allowed distance between position and look_at [m].
constexpr double kMinViewDistance = 1e-9;

std::string num(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

bool finite(const Vec3& v) { return v.allFinite(); }

bool validName(const std::string& s) {
    if (s.empty() || s == "." || s == "..") return false;
    for (char c : s) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                        c == '-' || c == '.';
        if (!ok) return false;
    }
    return true;
}

/// Full precision (round-trips through strtod).
std::string exact(double x) {
    if (x == 0.0) x = 0.0;  // no "-0."
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    std::string s = buf;
    // OpenCV writes reals with a decimal point or exponent; keep them reals when read back.
    if (s.find_first_of(".eEn") == std::string::npos) s += ".";
    return s;
}

void writeMatrix(std::ostream& out, const char* key, int rows, int cols, const double* rowMajor) {
    out << key << ": !!opencv-matrix\n   rows: " << rows << "\n   cols: " << cols << "\n   dt: d\n   data: [ ";
    for (int k = 0; k < rows * cols; ++k) out << (k ? ", " : "") << exact(rowMajor[k]);
    out << " ]\n";
}

}  // namespace

std::optional<CameraProblem> findCameraProblem(const CameraDef& d) {
    auto problem = [](std::string key, std::string message) {
        return std::optional<CameraProblem>(CameraProblem{std::move(key), std::move(message)});
    };
    if (!validName(d.name))
        return problem("name", "expected a non-empty name of letters, digits, '_', '-' or '.' (it names output "
                               "files), found '" + d.name + "'");
    if (!finite(d.position)) return problem("position", "expected finite coordinates, found " + vec(d.position));
    if (!finite(d.lookAt)) return problem("look_at", "expected finite coordinates, found " + vec(d.lookAt));
    if (!finite(d.up)) return problem("up", "expected a finite direction, found " + vec(d.up));
    const Vec3 view = d.lookAt - d.position;
    if (view.norm() < kMinViewDistance)
        return problem("look_at", "look_at " + vec(d.lookAt) + " equals position " + vec(d.position) +
                                      ": the viewing direction is undefined");
    if (d.up.norm() == 0.0) return problem("up", "expected a non-zero up direction, found " + vec(d.up));
    if (view.normalized().cross(d.up.normalized()).norm() < kMinUpSine)
        return problem("up", "up " + vec(d.up) + " is parallel to the viewing direction " +
                                 vec(view.normalized()) + " (look_at - position): the image rotation is undefined");
    if (d.width < 1 || d.height < 1 || d.width > kMaxImageSide || d.height > kMaxImageSide)
        return problem("resolution", "expected width and height in [1, " + std::to_string(kMaxImageSide) +
                                         "] px, found " + std::to_string(d.width) + " x " + std::to_string(d.height));
    const bool haveFov = d.verticalFovDeg.has_value();
    const bool haveLens = d.focalLengthMm.has_value();
    if (haveFov == haveLens)
        return problem(haveFov ? "focal_length_mm" : "vertical_fov_deg",
                       haveFov ? "give either vertical_fov_deg or focal_length_mm with sensor_height_mm, not both"
                               : "missing the field of view: give vertical_fov_deg, or focal_length_mm with "
                                 "sensor_height_mm");
    if (haveFov) {
        const double fov = *d.verticalFovDeg;
        if (!(fov > 0.0 && fov < 180.0))
            return problem("vertical_fov_deg", "expected a field of view in (0, 180) deg, found " + num(fov));
        if (d.sensorHeightMm || d.sensorWidthMm)
            return problem(d.sensorHeightMm ? "sensor_height_mm" : "sensor_width_mm",
                           "a sensor size goes with focal_length_mm, not with vertical_fov_deg");
    } else {
        if (!(*d.focalLengthMm > 0.0 && std::isfinite(*d.focalLengthMm)))
            return problem("focal_length_mm", "expected a focal length > 0 mm, found " + num(*d.focalLengthMm));
        if (!d.sensorHeightMm)
            return problem("sensor_height_mm", "focal_length_mm needs sensor_height_mm (the height that the " +
                                                   std::to_string(d.height) + " image rows span)");
        if (!(*d.sensorHeightMm > 0.0 && std::isfinite(*d.sensorHeightMm)))
            return problem("sensor_height_mm", "expected a sensor height > 0 mm, found " + num(*d.sensorHeightMm));
        if (d.sensorWidthMm) {
            const double w = *d.sensorWidthMm;
            const double expected = *d.sensorHeightMm * d.width / d.height;
            if (!(w > 0.0 && std::abs(w - expected) <= 1e-3 * expected))
                return problem("sensor_width_mm", "pixels are square, so the sensor width must be sensor_height_mm * "
                                                  "width / height = " + num(expected) + " mm, found " + num(w));
        }
    }
    if (!(d.fps > 0.0 && std::isfinite(d.fps))) return problem("fps", "expected a frame rate > 0 1/s, found " + num(d.fps));
    if (!(d.exposureS >= 0.0 && d.exposureS <= 1.0 / d.fps))
        return problem("exposure_s", "expected an exposure time in [0, 1/fps] = [0, " + num(1.0 / d.fps) +
                                         "] s, found " + num(d.exposureS));
    if (d.subframes < 1) return problem("subframes", "expected at least 1 sub-frame, found " + std::to_string(d.subframes));
    if (d.subframes > 1 && d.exposureS == 0.0)
        return problem("subframes", std::to_string(d.subframes) +
                                        " sub-frames need an exposure time: set exposure_s > 0 for motion blur");
    const ParticleColoring& c = d.coloring;
    if (!(std::isfinite(c.speedMin) && std::isfinite(c.speedMax) && c.speedMin >= 0.0 && c.speedMax > c.speedMin))
        return problem("speed_range", "expected [min, max] with 0 <= min < max [m/s], found [" + num(c.speedMin) +
                                          ", " + num(c.speedMax) + "]");
    if (!(d.playbackFps > 0.0 && std::isfinite(d.playbackFps)))
        return problem("playback_fps", "expected a playback rate > 0 1/s, found " + num(d.playbackFps));
    return std::nullopt;
}

void validateCameraDef(const CameraDef& def) {
    if (const auto p = findCameraProblem(def)) throw InputError("camera '" + def.name + "': " + p->key + ": " + p->message);
}

std::vector<double> subframeTimes(const CameraDef& def, double frameTime) {
    if (def.exposureS == 0.0) return {frameTime};
    std::vector<double> times;
    const int n = std::max(1, def.subframes);
    for (int k = 0; k < n; ++k) times.push_back(frameTime + (k + 0.5) * def.exposureS / n);
    return times;
}

PinholeCamera PinholeCamera::fromDef(const CameraDef& def) {
    validateCameraDef(def);
    PinholeCamera cam;
    cam.name = def.name;
    cam.width = def.width;
    cam.height = def.height;
    // Focal length in pixels: the vertical field of view spans `height` pixels edge to edge.
    const double f = def.verticalFovDeg ? (0.5 * def.height) / std::tan(0.5 * *def.verticalFovDeg * kPi / 180.0)
                                        : *def.focalLengthMm * def.height / *def.sensorHeightMm;
    cam.fx = cam.fy = f;
    // Pixel centres at integer coordinates (OpenCV): the image middle is at (width−1)/2, (height−1)/2.
    cam.cx = 0.5 * (def.width - 1);
    cam.cy = 0.5 * (def.height - 1);
    // Camera axes in world coordinates: z forward, x = z × up (right), y = z × x (down), right-handed.
    const Vec3 z = (def.lookAt - def.position).normalized();
    const Vec3 x = z.cross(def.up).normalized();
    const Vec3 y = z.cross(x);
    cam.R.row(0) = x.transpose();
    cam.R.row(1) = y.transpose();
    cam.R.row(2) = z.transpose();
    cam.t = -cam.R * def.position;
    return cam;
}

PixelProjection PinholeCamera::project(const Vec3& xWorld) const {
    const Vec3 p = toCamera(xWorld);
    PixelProjection out;
    out.depth = p.z();
    if (p.z() > 0.0) {
        out.u = fx * p.x() / p.z() + cx;
        out.v = fy * p.y() / p.z() + cy;
    } else {
        out.u = out.v = std::numeric_limits<double>::quiet_NaN();
    }
    return out;
}

Mat3 PinholeCamera::cameraMatrix() const {
    Mat3 K;
    K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
    return K;
}

Vec3 PinholeCamera::rodrigues() const {
    const Eigen::AngleAxisd aa(R);
    return aa.axis() * aa.angle();
}

double PinholeCamera::verticalFovDeg() const { return 2.0 * std::atan(0.5 * height / fy) * 180.0 / kPi; }

std::string PinholeCamera::calibrationYaml() const {
    std::ostringstream out;
    out << "%YAML:1.0\n---\n";
    out << "camera_name: \"" << name << "\"\n";
    out << "pixel_convention: \"OpenCV: the centre of pixel (column i, row j), row 0 at the top, is at "
           "(u, v) = (i, j); X_cam = R X_world + t, camera x right, y down, z forward; lengths in m\"\n";
    out << "image_width: " << width << "\n";
    out << "image_height: " << height << "\n";
    const Mat3 K = cameraMatrix();
    double k[9], r[9];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            k[3 * i + j] = K(i, j);
            r[3 * i + j] = R(i, j);
        }
    writeMatrix(out, "camera_matrix", 3, 3, k);
    const double dist[5] = {0, 0, 0, 0, 0};
    writeMatrix(out, "distortion_coefficients", 1, 5, dist);
    writeMatrix(out, "rotation_matrix", 3, 3, r);
    writeMatrix(out, "translation_vector", 3, 1, t.data());
    const Vec3 rv = rodrigues();
    writeMatrix(out, "rvec", 3, 1, rv.data());
    const Vec3 c = position();
    writeMatrix(out, "camera_position", 3, 1, c.data());
    out << "vertical_fov_deg: " << exact(verticalFovDeg()) << "\n";
    return out.str();
}

void PinholeCamera::writeCalibrationFile(const std::string& path) const { writeFileAtomic(path, calibrationYaml()); }

}  // namespace rasp
