#pragma once
// The largest displacement per frame a new track may make (LinkOptions::maxStep), derived from the
// footage, and what a given value leaves unlinked (docs/tracker.md, "No silent loss").
//
// Why: a particle that moves more than maxStep px between its first two frames never gets a second
// point; each of its detections starts a one-point track, which minLength drops — the particle is lost
// and nothing says so. Fast flights filmed at a low frame rate (scenes/measurements/flow_launch.yaml's
// camera: up to ≈ 25 px/frame against the default 20) lose whole tracks that way.
//
// The scan: the detections are linked again with maxStep = given · 1.5^k, k = 0 … 5 (to 7.6× the
// given value); each link counts the detections in no kept track ("unlinked"). The derived value is the
// smallest of the scan whose unlinked count is within 2 % of all detections of the scan's minimum:
// larger steps than needed only let young tracks take wrong partners in a dense flow, and the 2 %
// keeps a handful of noise detections, which no step links, from pushing it up. Linking is cheap next
// to detection (≈ 1 ms per frame of 20 particles), so the scan costs little.
#include <string>
#include <vector>

#include "sandbox/track/track_detect.h"
#include "sandbox/track/track_link.h"

namespace rasp {

/// One linking of the scan.
struct StepTrial {
    double maxStep = 0;          ///< [px/frame]
    size_t tracks = 0;           ///< tracks kept (≥ minLength points)
    long long unlinked = 0;      ///< detections in no kept track
};

struct StepChoice {
    double maxStep = 0;          ///< the value the tracks were linked with [px/frame]
    bool derived = false;        ///< taken from the scan (else the given value)
    StepTrial atGiven;           ///< the given value's linking
    StepTrial suggested;         ///< the scan's choice (= atGiven if nothing more is linked by a larger step)
    std::vector<StepTrial> scan;
    std::vector<ImageTrack> tracks;  ///< linked with maxStep
    /// Empty, or one sentence: what the given value left unlinked and the --max-step that would keep it.
    std::string warning;
};

/// Links `frames` (detections per frame, in order) with `given`, scans maxStep as above and, if
/// `derive`, links with the derived value. `given.maxStep` must be > 0.
StepChoice chooseMaxStep(const std::vector<std::vector<Detection>>& frames, const LinkOptions& given, bool derive);

}  // namespace rasp
