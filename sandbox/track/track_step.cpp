#include "sandbox/track/track_step.h"

#include <algorithm>
#include <cstdio>

namespace rasp {

namespace {

constexpr int kScanSteps = 6;          // given · 1.5^0 … 1.5^5
constexpr double kScanFactor = 1.5;
constexpr double kUnlinkedTolerance = 0.02;  // of all detections

std::vector<ImageTrack> link(const std::vector<std::vector<Detection>>& frames, const LinkOptions& o) {
    TrackLinker linker(o);
    for (const auto& f : frames) linker.add(f);
    return linker.finish();
}

StepTrial count(const std::vector<ImageTrack>& tracks, long long detections, double maxStep) {
    StepTrial t;
    t.maxStep = maxStep;
    t.tracks = tracks.size();
    long long linked = 0;
    for (const ImageTrack& tr : tracks) linked += static_cast<long long>(tr.points.size());
    t.unlinked = detections - linked;
    return t;
}

}  // namespace

StepChoice chooseMaxStep(const std::vector<std::vector<Detection>>& frames, const LinkOptions& given, bool derive) {
    long long detections = 0;
    for (const auto& f : frames) detections += static_cast<long long>(f.size());
    StepChoice c;
    std::vector<std::vector<ImageTrack>> linked;
    double step = given.maxStep;
    for (int k = 0; k < kScanSteps; ++k, step *= kScanFactor) {
        LinkOptions o = given;
        o.maxStep = step;
        linked.push_back(link(frames, o));
        c.scan.push_back(count(linked.back(), detections, step));
    }
    long long best = c.scan[0].unlinked;
    for (const StepTrial& t : c.scan) best = std::min(best, t.unlinked);
    const double tolerance = kUnlinkedTolerance * double(detections);
    size_t pick = 0;
    while (double(c.scan[pick].unlinked - best) > tolerance) ++pick;
    c.atGiven = c.scan[0];
    c.suggested = c.scan[pick];
    c.derived = derive && pick > 0;
    c.maxStep = c.derived ? c.suggested.maxStep : given.maxStep;
    c.tracks = std::move(linked[c.derived ? pick : 0]);
    if (pick > 0) {
        char b[400];
        std::snprintf(b, sizeof b,
                      "%lld of %lld detections were left unlinked at --max-step %.4g (%zu tracks); --max-step %.4g links "
                      "all but %lld of them (%zu tracks)",
                      c.atGiven.unlinked, detections, given.maxStep, c.atGiven.tracks, c.suggested.maxStep,
                      c.suggested.unlinked, c.suggested.tracks);
        c.warning = std::string(b) + (c.derived ? ": the tracks use the derived value" : ": the tracks use the given value");
    }
    return c;
}

}  // namespace rasp
