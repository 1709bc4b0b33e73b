#pragma once
// What a frame shows, saved so that frames can be rendered again after the run (`sandbox render OUT`,
// render/frames/render_command.cpp) from another viewpoint, at another resolution or colouring, without
// repeating the simulation.
//
// During a run with cameras, the frame recorder saves, in OUT/frames/states/:
//   tools.bin            once: time step, and per tool its name and triangle mesh in the tool's own frame
//                        (an analytic plane as the square patch the frames show);
//   cameras.yaml         once: the scene's `cameras` list as run (every key written out), for editing;
//   state_000012345.bin  at every step a (sub-)frame is taken: time, step, per particle centre, radius
//                        and speed, per tool its pose.
// Frames are rendered FROM the saved state in the run too (FrameRecorder::renderNow), so re-rendering
// with unchanged cameras reproduces the run's frames byte for byte. Single precision is enough: the
// renderer hands coordinates to OpenGL as floats anyway, and it halves the files (20 bytes a particle).
//
// Files are little-endian binary with a magic word and version; a truncated or foreign file is an
// InputError naming it.
#include <cstdint>
#include <string>
#include <vector>

#include "render/camera/camera.h"
#include "render/frames/offscreen_renderer.h"
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/engine/world.h"

namespace rasp {

/// The static part: what does not change during the run.
struct FrameScene {
    struct ToolShape {
        std::string name;
        TriMesh mesh;           ///< tool frame [m]
        bool isPlane = false;   ///< drawn in plane grey
    };
    double dt = 0;              ///< simulation time step [s] (frame k of a camera is at step round(k/fps/dt))
    std::vector<ToolShape> tools;
};

/// One instant.
struct FrameState {
    double time = 0;                       ///< [s]
    long long step = 0;
    std::vector<float> x;                  ///< particle centres, x0 y0 z0 x1 ... [m]
    std::vector<float> radius;             ///< [m]
    std::vector<float> speed;              ///< |v| [m/s]
    struct Pose {
        Mat3 rotation = Mat3::Identity();  ///< x_world = rotation · x_tool + origin
        Vec3 origin = Vec3::Zero();        ///< [m]
    };
    std::vector<Pose> tools;               ///< same order as FrameScene::tools

    size_t particles() const { return radius.size(); }
};

/// The static part of `w`: meshes of mesh tools, and for each analytic plane a square patch of half-side
/// `planeHalfSize` [m] about its origin.
FrameScene captureFrameScene(const World& w, double planeHalfSize);
FrameState captureFrameState(const World& w);

std::string encodeFrameScene(const FrameScene& s);
FrameScene decodeFrameScene(const std::string& bytes, const std::string& file);
std::string encodeFrameState(const FrameState& s);
FrameState decodeFrameState(const std::string& bytes, const std::string& file);

/// OUT/frames/states/state_000012345.bin
std::string frameStateFileName(long long step);

/// The frame as camera `def` sees it: spheres coloured per def.coloring (particle index = id), tools
/// except def.hideTools, time stamp and colour bar as def asks. Pointers into `scene` are kept: it must
/// outlive the returned content.
FrameContent frameContent(const CameraDef& def, const FrameScene& scene, const FrameState& state);

}  // namespace rasp
