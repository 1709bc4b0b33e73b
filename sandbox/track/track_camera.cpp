#include "sandbox/track/track_camera.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sandbox/core/errors.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

Eigen::Vector2d CalibratedCamera::project(const Vec3& xWorld) const {
    const Vec3 p = R * xWorld + t;
    if (!(p.z() > 0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    const double x = p.x() / p.z(), y = p.y() / p.z();
    const auto& d = distortion;
    // OpenCV calib3d: x'' = x (1 + k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 x y + p2 (r² + 2 x²), y likewise.
    const double r2 = x * x + y * y;
    const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
    const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
    const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
    return {K(0, 0) * xd + K(0, 1) * yd + K(0, 2), K(1, 1) * yd + K(1, 2)};
}

Eigen::Vector2d CalibratedCamera::normalised(double u, double v) const {
    const double yd = (v - K(1, 2)) / K(1, 1);
    const double xd = (u - K(0, 2) - K(0, 1) * yd) / K(0, 0);
    const auto& d = distortion;
    if (d[0] == 0 && d[1] == 0 && d[2] == 0 && d[3] == 0 && d[4] == 0) return {xd, yd};
    // Fixed-point inversion as in OpenCV's undistortPoints: x = (x_d − tangential(x)) / radial(x).
    double x = xd, y = yd;
    for (int it = 0; it < 20; ++it) {
        const double r2 = x * x + y * y;
        const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
        const double dx = 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
        const double dy = d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
        x = (xd - dx) / radial;
        y = (yd - dy) / radial;
    }
    return {x, y};
}

Vec3 CalibratedCamera::rayDirection(double u, double v) const {
    const Eigen::Vector2d n = normalised(u, v);
    return (R.transpose() * Vec3(n.x(), n.y(), 1.0)).normalized();
}

PlanePoint pixelToPlane(const CalibratedCamera& cam, const WorldPlane& plane, double u, double v) {
    const Vec3 c = cam.position();
    const Vec3 d = cam.rayDirection(u, v);
    const double denom = d.dot(plane.normal);
    PlanePoint out;
    if (std::abs(denom) < 1e-12) return out;
    const double s = (plane.point - c).dot(plane.normal) / denom;  // ray parameter [m]
    if (!(s > 0)) return out;
    out.x = c + s * d;
    out.ok = true;
    return out;
}

namespace {

/// A matrix entry: {rows, cols, dt, data} (OpenCV), nested rows, or a flat list. Row-major values.
std::vector<double> readMatrix(const YamlNode& n, int rows, int cols) {
    const std::string shape = std::to_string(rows) + " x " + std::to_string(cols);
    std::vector<double> out;
    if (n.isMap()) {
        n.expectMap({"rows", "cols", "dt", "data"});
        const int r = n.requireInt("rows", "number of rows");
        const int c = n.requireInt("cols", "number of columns");
        if (!(r * c == rows * cols && (r == rows || r == cols)))
            n.fail("expected a " + shape + " matrix, found rows: " + std::to_string(r) + ", cols: " + std::to_string(c));
        if (n.has("dt")) {
            const std::string dt = n.at("dt", "").asString();
            if (dt != "d" && dt != "f") n.at("dt", "").failExpected("dt: d or f (a floating-point matrix)");
        }
        const YamlNode data = n.at("data", "the matrix entries, row-major");
        if (!data.isSequence() || int(data.size()) != rows * cols)
            data.failExpected(std::to_string(rows * cols) + " numbers (" + shape + ", row-major)");
        for (const YamlNode& x : data.items()) out.push_back(x.asDouble());
        return out;
    }
    if (!n.isSequence()) n.failExpected("a " + shape + " matrix");
    const std::vector<YamlNode> items = n.items();
    if (!items.empty() && items[0].isScalar()) {
        if (int(items.size()) != rows * cols)
            n.failExpected("a " + shape + " matrix (" + std::to_string(rows * cols) + " numbers, row-major)");
        for (const YamlNode& x : items) out.push_back(x.asDouble());
        return out;
    }
    if (int(items.size()) != rows) n.failExpected("a " + shape + " matrix (rows or a flat list of " +
                                                  std::to_string(rows * cols) + " numbers)");
    for (const YamlNode& row : items) {
        if (!row.isSequence() || int(row.size()) != cols) row.failExpected("a row of " + std::to_string(cols) + " numbers");
        for (const YamlNode& x : row.items()) out.push_back(x.asDouble());
    }
    return out;
}

}  // namespace

CalibratedCamera parseCameraCalibration(const std::string& text, const std::string& fileName) {
    // "%YAML:1.0" → comment; "!!opencv-matrix" → removed (same line numbers).
    std::string clean;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("%YAML", 0) == 0) line = "# " + line;
        for (size_t p; (p = line.find("!!opencv-matrix")) != std::string::npos;) line.erase(p, 15);
        clean += line + "\n";
    }
    const YamlDocument doc = YamlDocument::fromString(clean, fileName);
    const YamlNode root = doc.root();
    root.expectMap({"camera_name", "pixel_convention", "image_width", "image_height", "camera_matrix",
                    "distortion_coefficients", "rotation_matrix", "rvec", "translation_vector", "camera_position",
                    "vertical_fov_deg"});
    CalibratedCamera cam;
    cam.width = root.requireInt("image_width", "image width [px]", Range::atLeast(1));
    cam.height = root.requireInt("image_height", "image height [px]", Range::atLeast(1));
    const std::vector<double> k = readMatrix(root.at("camera_matrix", "K = [fx 0 cx; 0 fy cy; 0 0 1] [px]"), 3, 3);
    for (int i = 0; i < 9; ++i) cam.K(i / 3, i % 3) = k[i];
    const YamlNode kn = root.at("camera_matrix", "");
    if (!(cam.K(0, 0) > 0 && cam.K(1, 1) > 0) || cam.K(1, 0) != 0 || cam.K(2, 0) != 0 || cam.K(2, 1) != 0 ||
        cam.K(2, 2) != 1)
        kn.fail("expected [fx, s, cx, 0, fy, cy, 0, 0, 1] with fx, fy > 0");
    if (auto d = root.find("distortion_coefficients")) {
        if (!d->isSequence() && !d->isMap()) d->failExpected("k1 k2 p1 p2 [k3]");
        // 4 or 5 coefficients (OpenCV allows more for the rational model, which we do not implement).
        std::vector<double> dc;
        try {
            dc = readMatrix(*d, 1, 5);
        } catch (const InputError&) {
            dc = readMatrix(*d, 1, 4);
            dc.push_back(0.0);
        }
        for (int i = 0; i < 5; ++i) cam.distortion[i] = dc[i];
    }
    const bool haveR = root.has("rotation_matrix");
    if (haveR) {
        const std::vector<double> r = readMatrix(root.at("rotation_matrix", ""), 3, 3);
        for (int i = 0; i < 9; ++i) cam.R(i / 3, i % 3) = r[i];
        if (!(cam.R * cam.R.transpose() - Mat3::Identity()).isZero(1e-6) || cam.R.determinant() < 0)
            root.at("rotation_matrix", "").fail("expected a rotation matrix (orthonormal, determinant +1)");
    }
    if (auto rv = root.find("rvec")) {
        const std::vector<double> r = readMatrix(*rv, 3, 1);
        const Vec3 w(r[0], r[1], r[2]);
        const Mat3 Rr = w.norm() > 0 ? Mat3(Eigen::AngleAxisd(w.norm(), w.normalized())) : Mat3::Identity();
        if (!haveR) cam.R = Rr;
        else if (!(Rr - cam.R).isZero(1e-6)) rv->fail("rvec disagrees with rotation_matrix");
    } else if (!haveR) {
        root.fail("missing rotation_matrix (3 x 3, world -> camera) or rvec (Rodrigues vector [rad])");
    }
    const std::vector<double> tv = readMatrix(root.at("translation_vector", "t [m], X_cam = R X_world + t"), 3, 1);
    cam.t = Vec3(tv[0], tv[1], tv[2]);
    if (auto c = root.find("camera_position")) {
        const std::vector<double> p = readMatrix(*c, 3, 1);
        if ((Vec3(p[0], p[1], p[2]) - cam.position()).norm() > 1e-6 * (1 + cam.position().norm()))
            c->fail("camera_position disagrees with -R^T t from rotation_matrix and translation_vector");
    }
    return cam;
}

CalibratedCamera readCameraCalibration(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError("cannot read camera calibration '" + path + "'");
    std::stringstream s;
    s << f.rdbuf();
    return parseCameraCalibration(s.str(), path);
}

std::vector<double> parseNumberList(const std::string& option, const std::string& value) {
    std::vector<double> v;
    std::stringstream ss(value);
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double x = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0' || !std::isfinite(x))
            throw InputError(option + ": expected numbers separated by commas, found '" + value + "'");
        v.push_back(x);
    }
    return v;
}

WorldPlane parsePlaneOption(const std::string& option, const std::string& value) {
    const std::vector<double> v = parseNumberList(option, value);
    WorldPlane p;
    // "--plane-y 0", "--surface-z 0.038": the option's last letter names the normal's axis.
    const char axis = option.size() >= 3 && option[option.size() - 2] == '-' ? option.back() : 0;
    if (axis == 'x' || axis == 'y' || axis == 'z') {
        if (v.size() != 1) throw InputError(option + ": expected one coordinate [m], found '" + value + "'");
        const int a = axis - 'x';
        p.normal = Vec3::Unit(a);
        p.point = v[0] * Vec3::Unit(a);
        return p;
    }
    if (v.size() != 6)
        throw InputError(option + ": expected px,py,pz,nx,ny,nz (a point [m] and a normal), found '" + value + "'");
    p.point = Vec3(v[0], v[1], v[2]);
    p.normal = Vec3(v[3], v[4], v[5]);
    if (p.normal.norm() == 0) throw InputError(option + ": the normal is zero in '" + value + "'");
    p.normal.normalize();
    return p;
}

}  // namespace rasp
