#pragma once
// The camera model of `sandbox track`: a calibrated pinhole camera (OpenCV conventions, render/camera/camera.h)
// read from a calibration file, and the mapping of an image point back to the world on a known plane.
//
// One camera sees a ray per pixel, not a point; with a single camera the depth comes from a plane the
// particles are known to move in (the measurement plane of a side view, e.g. y = 0 through the cutter
// axis). A point off that plane is mapped to where its ray meets the plane, an error that grows with its
// distance from the plane times the ray's obliquity (docs/tracker.md).
//
// Calibration files accepted (readCameraCalibration):
//  - the file our renderer writes (render/camera/camera.h calibrationYaml): OpenCV FileStorage YAML with a
//    "%YAML:1.0" first line and !!opencv-matrix entries {rows, cols, dt, data};
//  - a user's OpenCV calibration in the same layout (cv::FileStorage output), with optional non-zero
//    distortion_coefficients (k1 k2 p1 p2 [k3], the Brown–Conrady model of OpenCV's calib3d);
//  - the same keys in plain YAML, with a matrix given as nested rows ([[fx, 0, cx], ...]) or a flat list.
// yaml-cpp rejects the "%YAML:1.0" directive (YAML 1.x wants "%YAML 1.0") and does not know the opencv
// tag's meaning, so the directive line is commented out and the tag removed before parsing; line numbers
// are kept so that errors point at the user's file.
#include <array>
#include <string>
#include <vector>

#include "sandbox/core/types.h"

namespace rasp {

/// A calibrated camera. X_cam = R X_world + t; u = fx x' + cx, v = fy y' + cy with (x', y') the
/// distorted normalised coordinates (OpenCV's model). Lengths [m], pixels [px].
struct CalibratedCamera {
    int width = 0, height = 0;                       ///< image size [px]
    Mat3 K = Mat3::Identity();                       ///< [fx 0 cx; 0 fy cy; 0 0 1] [px]
    std::array<double, 5> distortion{0, 0, 0, 0, 0}; ///< k1 k2 p1 p2 k3 [-]
    Mat3 R = Mat3::Identity();                       ///< rotation world → camera
    Vec3 t = Vec3::Zero();                           ///< translation world → camera [m]

    Vec3 position() const { return -R.transpose() * t; }  ///< optical centre, world [m]
    /// Projection of a world point with distortion [px]; NaN if the point is not in front of the camera.
    Eigen::Vector2d project(const Vec3& xWorld) const;
    /// Undistorted normalised image coordinates (x/z, y/z) of pixel (u, v): OpenCV's undistortPoints
    /// iteration (fixed-point on the inverse of the distortion polynomial, 20 steps).
    Eigen::Vector2d normalised(double u, double v) const;
    /// World direction of the ray through pixel (u, v), unit.
    Vec3 rayDirection(double u, double v) const;
};

/// A plane in the world: the points x with (x − point) · normal = 0. [m], unit normal.
struct WorldPlane {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::UnitY();
};

/// Where the ray through pixel (u, v) meets `plane` [m]. `ok` is false if the ray is parallel to the plane
/// or meets it behind the camera.
struct PlanePoint {
    Vec3 x = Vec3::Zero();
    bool ok = false;
};
PlanePoint pixelToPlane(const CalibratedCamera& cam, const WorldPlane& plane, double u, double v);

/// Reads a calibration file (formats above). Required: image_width, image_height, camera_matrix,
/// rotation_matrix (or rvec, a Rodrigues vector), translation_vector; optional distortion_coefficients.
/// Other keys of our renderer's file (camera_name, pixel_convention, camera_position, vertical_fov_deg,
/// rvec next to rotation_matrix) are read as checks or ignored as documented; an unknown key is an error.
/// Throws InputError "FILE:LINE (key): expected ..., found ...".
CalibratedCamera readCameraCalibration(const std::string& path);
/// Same from text (`fileName` names it in messages).
CalibratedCamera parseCameraCalibration(const std::string& text, const std::string& fileName);

/// "--plane-y 0" style planes (an option ending in -x, -y or -z: the plane normal to that axis through
/// that coordinate) and "--plane px,py,pz,nx,ny,nz". Throws InputError naming `option`.
WorldPlane parsePlaneOption(const std::string& option, const std::string& value);

/// "1,2.5,-3": comma-separated finite numbers. Throws InputError naming `option` and the text.
std::vector<double> parseNumberList(const std::string& option, const std::string& value);

}  // namespace rasp
