#pragma once
// Offscreen rendering of one frame with OSMesa (Mesa's software OpenGL, llvmpipe): no display, no GPU.
// What is drawn, how, and why is explained at the top of offscreen_renderer.cpp; the camera model and
// pixel convention are those of render/camera/camera.h.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera/camera.h"
#include "render/image/image.h"
#include "render/image/overlay.h"
#include "sandbox/geometry/tri_mesh.h"

namespace rasp {

/// A triangle mesh placed in the world: x_world = rotation · x_mesh + origin (a ToolPose, sandbox/engine/tool.h).
struct MeshDraw {
    const TriMesh* mesh = nullptr;     ///< [m], in its own frame; must outlive the render() call
    Mat3 rotation = Mat3::Identity();
    Vec3 origin = Vec3::Zero();        ///< [m]
    Rgb8 color{170, 175, 185};
    bool smooth = false;               ///< false: one normal per face (sharp teeth); true: area-weighted
                                       ///< vertex normals over the triangles that share a vertex index
};

/// Everything in one frame. World frame, SI units.
struct FrameContent {
    std::vector<Vec3> sphereCenters;   ///< [m]
    std::vector<double> sphereRadii;   ///< [m], one per centre
    std::vector<Rgb8> sphereColors;    ///< one per centre
    std::vector<MeshDraw> meshes;
    Rgb8 background{30, 30, 30};
    std::vector<std::string> overlayLines;  ///< drawn top left, e.g. formatTimeStamp(t)
    std::optional<ColorBarSpec> colorBar;   ///< drawn on the right edge
};

/// What the last render() drew.
struct RenderStats {
    size_t spheres = 0;        ///< spheres in the FrameContent
    size_t spheresDrawn = 0;   ///< sent to OpenGL: in front of the camera and not hidden behind others
};

/// Owns one OSMesa context (RGBA 8 bit, 24-bit depth, OpenGL 3.3 core) and its colour buffer for frames
/// of a fixed size. Not thread-safe; one renderer per thread (render() makes its context current).
class OffscreenRenderer {
public:
    /// Throws std::invalid_argument for a size outside [1, 16384] px, std::runtime_error if OSMesa cannot
    /// create the context or compile the shaders.
    OffscreenRenderer(int width, int height);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    int width() const;
    int height() const;
    /// GL_RENDERER and GL_VERSION of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core
    /// Profile) Mesa 22.3.6".
    std::string glDescription() const;

    /// Skip spheres that nearer spheres certainly hide (render/frames/occlusion_culling.h; on by default). The
    /// image is the same either way; only the time differs.
    void setOcclusionCulling(bool on);
    RenderStats lastStats() const;

    /// Renders `content` as seen by `camera` (whose resolution must equal the renderer's, else
    /// std::invalid_argument), then draws the overlay lines and colour bar. The same inputs give the same
    /// bytes. Throws std::invalid_argument for mismatched sphere arrays or a null mesh, std::runtime_error
    /// on an OpenGL error.
    Image render(const PinholeCamera& camera, const FrameContent& content);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rasp
