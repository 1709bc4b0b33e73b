#pragma once
// Frames of the scene's cameras during a run: an observer of the step loop, like the VTK writer.
//
// Camera c takes frame k at t = k / fps (k = 0, 1, ...). Each frame averages the sub-frames of its
// exposure (render/camera/camera.h, subframeTimes); a sub-frame is rendered at the step nearest to its time,
// so the frame times are exact to ±dt/2 (dt ≤ 1/fps is checked when the scene is read). Frames go to
// OUT/frames/CAMERA/frame_000123.png, the pinhole calibration to OUT/frames/CAMERA/calibration.yaml,
// and at the end of the run the frames are encoded to OUT/frames/CAMERA.mp4 (H.264, yuv420p, at the
// camera's playback_fps) with ffmpeg. With saveStates, what each (sub-)frame shows is also saved in
// OUT/frames/states (render/frames/frame_state.h), and frames are rendered from that saved state, so that
// `sandbox render OUT` can render them again later, from other viewpoints.
//
// State kept across a restart: the next frame's index and the sub-frames of a frame in progress.
#include <memory>
#include <string>
#include <vector>

#include "render/camera/camera.h"
#include "render/frames/frame_state.h"
#include "render/image/image.h"
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/engine/world.h"

namespace rasp {

class OffscreenRenderer;

/// Encodes FRAME_DIR/frame_%06d.png into `mp4` (H.264, yuv420p, bit-exact flags, at playbackFps) with
/// ffmpeg, through a temporary file renamed at the end. Returns false (after a warning naming the
/// command) if ffmpeg failed; the PNG frames are complete either way.
bool encodeFrameVideo(const std::string& frameDir, const std::string& mp4, double playbackFps, long long frames,
                      bool quiet);

class FrameRecorder {
public:
    FrameRecorder(const std::vector<CameraDef>& cameras, const World& w, const std::string& outDir, bool saveStates);
    ~FrameRecorder();
    FrameRecorder(const FrameRecorder&) = delete;
    FrameRecorder& operator=(const FrameRecorder&) = delete;

    /// Fresh run: removes an earlier run's frames, writes the calibration files, renders what is due at
    /// t = 0.
    void start(const World& w);
    /// After every step.
    void afterStep(const World& w);
    /// At the end of a complete run: encodes each camera's frames into an MP4. Returns false (after a
    /// warning naming the command) if ffmpeg failed; the PNG frames are complete either way.
    bool encodeVideos(bool quiet) const;

    std::string saveState() const;
    void loadState(const std::string& blob);

    /// Frames written so far, over all cameras, and the wall time spent rendering them [s].
    long long framesWritten() const { return framesWritten_; }
    double renderSeconds() const { return renderSeconds_; }

private:
    struct Camera {
        CameraDef def;
        PinholeCamera pin;
        std::string dir;                       ///< OUT/frames/NAME
        long long nextFrame = 0;               ///< index of the frame in progress
        int nextSub = 0;                       ///< its next sub-frame
        std::vector<Image> subImages;          ///< sub-frames rendered so far
        std::vector<long long> subSteps;       ///< steps of its sub-frames
        std::shared_ptr<OffscreenRenderer> renderer;
    };
    void schedule(Camera& c, double dt) const;
    Image renderNow(Camera& c, const World& w);

    std::vector<Camera> cams_;
    std::string statesDir() const { return outDir_ + "/frames/states"; }

    FrameScene scene_;                   ///< tool meshes (analytic planes as square patches)
    FrameState state_;                   ///< the last state rendered (shared by cameras at one step)
    bool haveState_ = false;
    std::string outDir_;
    double dt_ = 0;
    bool saveStates_ = false;
    long long framesWritten_ = 0;
    double renderSeconds_ = 0;
};

}  // namespace rasp
