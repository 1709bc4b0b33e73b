#pragma once
// The high-speed camera: its definition as a user writes it (CameraDef, the `camera` block of a scene)
// and the pinhole model built from it (PinholeCamera), in OpenCV's conventions so that the calibration
// file written next to the frames can be used with cv::projectPoints and friends unchanged.
//
// Conventions (OpenCV, "Camera Calibration and 3D Reconstruction", calib3d module):
// - Camera frame: x to the right in the image, y down, z forward along the optical axis.
// - Extrinsics: X_cam = R · X_world + t; the optical centre in the world is C = −Rᵀ t.
// - Intrinsics: u = fx · x/z + cx, v = fy · y/z + cy, no distortion. Pixels are square, fx = fy.
// - Pixel coordinates: the CENTRE of pixel (column i, row j), row 0 at the top of the image, is at
//   (u, v) = (i, j) exactly; the image covers u ∈ [−0.5, width − 0.5], v ∈ [−0.5, height − 0.5]. The
//   optical axis passes through the middle of the image, so cx = (width − 1)/2, cy = (height − 1)/2.
// - Field of view and sensor: the vertical field of view spans the full image height (height pixels,
//   edge to edge), fy = (height/2) / tan(vfov/2); with a lens and sensor, fy = focal · height / sensor
//   height (focal length over pixel pitch).
// The renderer (render/frames/offscreen_renderer.cpp) uses the same numbers: a mesh triangle covers the pixels
// whose centres lie inside its projection, and a sphere exactly the pixels whose centre ray hits it.
#include <optional>
#include <string>
#include <vector>

#include "render/image/color_map.h"
#include "sandbox/core/types.h"

namespace rasp {

/// A camera as the scene describes it. World frame, SI units (z up in our scenes), except where a name
/// says otherwise (_deg, _mm). Exactly one of verticalFovDeg or focalLengthMm (with sensorHeightMm).
struct CameraDef {
    std::string name = "camera";        ///< names the output files; letters, digits, '_', '-', '.'
    Vec3 position = Vec3::Zero();       ///< optical centre, world [m]
    Vec3 lookAt = Vec3::UnitX();        ///< a point on the optical axis in front of the camera, world [m]
    Vec3 up = Vec3::UnitZ();            ///< world direction that appears upwards in the image [-]; need
                                        ///< not be perpendicular to the view direction, only not parallel
    std::optional<double> verticalFovDeg;  ///< full vertical field of view [deg], in (0, 180)
    std::optional<double> focalLengthMm;   ///< lens focal length [mm]
    std::optional<double> sensorHeightMm;  ///< height of the active sensor area that `height` pixels span [mm]
    std::optional<double> sensorWidthMm;   ///< optional check: must be sensorHeightMm · width/height (square pixels)
    int width = 0;                      ///< image width [px]
    int height = 0;                     ///< image height [px]
    double fps = 0;                     ///< frame rate [1/s]; frame k is taken at t = k / fps
    double exposureS = 0;               ///< exposure time [s], ≤ 1/fps; 0 = instantaneous, no motion blur
    int subframes = 1;                  ///< images averaged over the exposure (≥ 1; > 1 needs exposureS > 0)
    ParticleColoring coloring;          ///< by speed (with its range), by id, or fixed
    Rgb8 background{30, 30, 30};        ///< background colour
    bool showColorBar = true;           ///< draw the speed colour bar (only with coloring by speed)
    bool showTime = true;               ///< draw the simulated time in the top left corner
    double playbackFps = 30;            ///< frame rate of the encoded video [1/s]
    std::vector<std::string> hideTools; ///< tools not drawn (e.g. the tray's front wall in a side view)
};

/// What is wrong with a CameraDef: the scene key it concerns ("look_at", "resolution", …) and why.
struct CameraProblem {
    std::string key;
    std::string message;
};

/// The first problem of `def`, or nothing if it describes a camera that can render: look_at equal to
/// position, an up vector parallel to the view direction (or zero), resolution < 1 px or > 16384 px,
/// neither or both of fov and focal length, fov outside (0, 180) deg, a non-positive focal length or
/// sensor size, a sensor width that makes pixels non-square, fps ≤ 0, exposure outside [0, 1/fps],
/// subframes < 1 or > 1 without exposure, an empty speed range, non-finite numbers, a bad name.
std::optional<CameraProblem> findCameraProblem(const CameraDef& def);

/// Throws InputError "camera 'NAME': KEY: MESSAGE" for the first problem of `def`.
void validateCameraDef(const CameraDef& def);

/// Times [s] of the images averaged into the frame taken at `frameTime` [s]: the shutter is open over
/// [frameTime, frameTime + exposureS], and sub-frame k of n is taken at the middle of its slice,
/// frameTime + (k + ½) · exposureS / n. With exposureS = 0: just {frameTime}.
std::vector<double> subframeTimes(const CameraDef& def, double frameTime);

/// Projection of one world point.
struct PixelProjection {
    double u = 0, v = 0;  ///< pixel coordinates [px] (pixel centres at integers); NaN if depth ≤ 0
    double depth = 0;     ///< z in the camera frame [m]; ≤ 0 means at or behind the camera
};

/// Ideal pinhole camera in OpenCV conventions (see the top of this file). Build it with fromDef().
struct PinholeCamera {
    std::string name;
    int width = 0, height = 0;    ///< [px]
    double fx = 0, fy = 0;        ///< focal length in pixels [px]
    double cx = 0, cy = 0;        ///< principal point [px]
    Mat3 R = Mat3::Identity();    ///< rotation world → camera (rows: camera x, y, z axes in world coordinates)
    Vec3 t = Vec3::Zero();        ///< translation world → camera [m]

    /// Validates `def` (InputError as validateCameraDef) and builds the camera.
    static PinholeCamera fromDef(const CameraDef& def);

    Vec3 toCamera(const Vec3& xWorld) const { return R * xWorld + t; }
    /// u = fx·x/z + cx, v = fy·y/z + cy of X_cam = R·X + t.
    PixelProjection project(const Vec3& xWorld) const;
    /// Optical centre in the world, −Rᵀ t [m].
    Vec3 position() const { return -R.transpose() * t; }
    /// K = [fx 0 cx; 0 fy cy; 0 0 1].
    Mat3 cameraMatrix() const;
    /// R as a Rodrigues rotation vector (axis · angle [rad]), as cv::Rodrigues returns it.
    Vec3 rodrigues() const;
    /// Full vertical field of view, 2·atan((height/2)/fy) [deg].
    double verticalFovDeg() const;

    /// The calibration file's text: OpenCV FileStorage YAML ("%YAML:1.0") with image_width,
    /// image_height, camera_matrix (3×3), distortion_coefficients (1×5 zeros, k1 k2 p1 p2 k3),
    /// rotation_matrix (3×3), translation_vector (3×1) [m], rvec (3×1) [rad], camera_position (3×1,
    /// world) [m], plus camera_name, vertical_fov_deg and pixel_convention. Numbers with 17
    /// significant digits (they read back bit-identically).
    std::string calibrationYaml() const;
    /// Writes calibrationYaml() to `path` atomically (sandbox/core/atomic_file.h).
    void writeCalibrationFile(const std::string& path) const;
};

}  // namespace rasp
