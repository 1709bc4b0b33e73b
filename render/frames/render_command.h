#pragma once
// `sandbox render RUN_DIR`: renders a finished (or interrupted) run's frames again from the states it
// saved (RUN_DIR/frames/states, render/frames/frame_state.h), with the run's cameras or changed ones, so that a
// long run need not be repeated to try another viewpoint, resolution or colouring.
//
// Cameras come from RUN_DIR/frames/states/cameras.yaml (the run's, every key written out) or from
// --cameras FILE (a YAML file with a top-level `cameras:` list, the scene format), and --set edits keys in
// them as it does in scenes (`--set cameras.0.position=[0.1,-0.2,0.02]`). A camera's frame k needs the
// saved state at t = k/fps (and at its sub-frame times): the run saved the states its own cameras
// needed, so a changed camera may use any fps whose frame times fall on those (the run's fps, or an
// integer fraction of it) and the same or no exposure; anything else is an error that says which fps
// would work. Frames, calibration files and MP4s are written as a run writes them, into
// OUT/CAMERA/frame_%06d.png, OUT/CAMERA/calibration.yaml and OUT/CAMERA.mp4 (OUT defaults to RUN_DIR/render).
#include <string>
#include <vector>

namespace rasp {

struct RenderOptions {
    std::string runDir;
    std::string outDir;                   ///< "" = runDir/render
    std::string camerasFile;              ///< "" = runDir/frames/states/cameras.yaml
    std::vector<std::string> overrides;   ///< --set cameras.N.key=value
    std::vector<std::string> only;        ///< --camera NAME (repeatable): render only these
    bool video = true;                    ///< encode an MP4 per camera
    bool quiet = false;
};

/// Returns the process exit code (0 ok). Input problems throw InputError (file, key path, what).
int renderCommand(const RenderOptions& opt);

}  // namespace rasp
