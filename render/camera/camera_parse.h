#pragma once
// The `camera` block of a scene file → CameraDef (render/camera/camera.h). Keys, units and defaults:
//
//   name: side_view                  # names the output files (default "camera")
//   position: [0.10, -0.05, 0.02]    # optical centre, world [m]                      (required)
//   look_at: [0, 0, 0.005]           # a point on the optical axis [m]                (required)
//   up: [0, 0, 1]                    # world direction that is up in the image (default +z)
//   vertical_fov_deg: 30             # either this (full vertical field of view, (0, 180) deg) ...
//   focal_length_mm: 50              # ... or a lens focal length [mm]
//   sensor_height_mm: 12.8           #     with the height of the sensor that the image rows span [mm]
//   sensor_width_mm: 20.48           #     optional check: = sensor_height_mm * width / height (square pixels)
//   resolution: [1280, 800]          # [width, height] px                             (required)
//   fps: 10000                       # frame rate [1/s]                               (required)
//   exposure_s: 5.0e-5               # exposure time [s], 0 <= exposure <= 1/fps (default 0: no blur)
//   subframes: 4                     # images averaged over the exposure (default 1)
//   color_by: speed                  # speed | id | fixed (default speed)
//   color: [0.8, 0.8, 0.8]           # colour for color_by: fixed, [r, g, b] in [0, 1] or "#rrggbb"
//   speed_range: [0, 5]              # [min, max] of the speed colour map [m/s] (default [0, 5])
//   background: "#1e1e1e"            # background colour (default [0.118, 0.118, 0.118])
//   colorbar: true                   # speed colour bar (default true; drawn only with color_by: speed)
//   timestamp: true                  # simulated time in the top left corner (default true)
//   playback_fps: 30                 # frame rate of the encoded video [1/s] (default 30)
//
// Unknown keys are errors (with a did-you-mean suggestion), and every problem that findCameraProblem()
// reports is located at the key it concerns.
#include <string>
#include <vector>

#include "render/camera/camera.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

/// Reads and validates one camera block. Throws InputError "FILE:LINE (key.path): ...".
CameraDef parseCameraDef(const YamlNode& node);

/// The scene's `cameras` list: each item a camera block; names unique; fps at most 1/dt (a frame per
/// step at most); hide_tools only names of `toolNames`.
std::vector<CameraDef> parseCameraList(const YamlNode& node, double dt, const std::vector<std::string>& toolNames);

/// `cameras:` YAML for `cameras` with every key written out (numbers exact to the last bit), so that
/// parseCameraList() reads back the same definitions. Saved next to a run's frame states for
/// `sandbox render` (render/frames/frame_state.h), where the user may edit it.
std::string cameraListYaml(const std::vector<CameraDef>& cameras);

}  // namespace rasp
