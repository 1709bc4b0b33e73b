#pragma once
// `sandbox track VIDEO_OR_FRAME_DIR --camera CAMERA.yaml -o OUT --fps F --plane-y Y [options]`:
// particle tracking in high-speed footage (docs/tracker.md). Reads the frames (sandbox/track/track_frames.h),
// models the static background, detects particles per frame (sandbox/track/track_detect.h), links them into
// tracks (sandbox/track/track_link.h), maps them onto the measurement plane through the calibrated camera
// (sandbox/track/track_camera.h) and writes, atomically:
//   OUT/tracks.csv     track,t,x,y,z — the flow_tracks format that `sandbox diagnose` reads
//   OUT/metrics.json   flow metrics in the schema of a run's metrics.json (sandbox/track/track_metrics.h), over
//                      all tracks, or with --surface over the tracks crossing it, at the crossing
//   OUT/metrics.csv    one row per counted track, in a run's metrics.csv columns
//   OUT/detections.csv frame,u,v,area,mass of every detection [px]
//   OUT/overlay.mp4    the frames with the tracks drawn on them (unless --no-overlay)
#include <string>
#include <vector>

#include "sandbox/track/track_camera.h"
#include "sandbox/track/track_detect.h"
#include "sandbox/track/track_link.h"
#include "sandbox/track/track_step.h"
#include "sandbox/track/track_metrics.h"

namespace rasp {

struct TrackOptions {
    std::string input;            ///< video file or directory of PNG frames
    std::string calibration;      ///< camera calibration file (sandbox/track/track_camera.h)
    std::string outDir;
    double fps = 0;               ///< camera frame rate [1/s] (required: a video's own rate is often the playback rate)
    double exposureS = 0;         ///< exposure [s]; frame times are put at the middle of the exposure
    bool havePlane = false;
    WorldPlane plane;             ///< the measurement plane (required)
    Vec3 forward = Vec3::UnitX(); ///< flow frame, as the scene's metrics block (default x forward, z up)
    Vec3 up = Vec3::UnitZ();
    bool haveSurface = false;
    WorldPlane surface;           ///< measurement surface of the metrics (as a scene's metrics.surface)
    bool haveBounds = false;
    Box3 surfaceBounds;           ///< crossing points outside are not counted [m]
    DetectOptions detect;
    LinkOptions link;
    /// --max-step not given: derive it from the footage (sandbox/track/track_step.h); given: use it, and
    /// warn with the value that would link what it left unlinked.
    bool deriveMaxStep = true;
    int fitFrames = 5;            ///< points of a track's velocity fit (≥ 2)
    int bins = 30;                ///< histogram bins in metrics.json
    int backgroundFrames = 31;    ///< frames in the median background (odd)
    bool overlay = true;
    double overlayFps = 30;       ///< playback rate of overlay.mp4 [1/s]
    bool quiet = false;
};

/// What one run of the tracker found (also printed unless quiet).
struct TrackResult {
    int frames = 0;
    long long detections = 0;
    size_t tracks = 0;
    double maxStep = 0;            ///< the --max-step the tracks were linked with [px/frame]
    bool maxStepDerived = false;   ///< it was derived from the footage
    long long unlinked = 0;        ///< detections in no track
    std::string warning;           ///< what was left unlinked at the given --max-step (empty: nothing)
    double detectLinkSeconds = 0;  ///< wall time of detection + linking (not background, I/O of outputs)
};

/// Runs the tracker; throws InputError on bad input.
TrackResult runTracker(const TrackOptions& o);

/// The command: run, print; returns the exit code (2 on bad input, via main's handler). The options come
/// from the command line (sandbox/cli), which checks each value and that the required ones are there.
int trackCommand(const TrackOptions& o);

}  // namespace rasp
