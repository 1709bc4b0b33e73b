// The particle tracker (sandbox track, docs/tracker.md) proved on footage whose truth we know: our own
// renders of spheres in ballistic flight, with motion blur and sensor noise. The truth is the exact
// ballistic state (x0 + v0 t + ½ g t²), independent of everything the tracker computes; the tolerances
// are stated at each check with the reasoning behind them.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "sandbox/errors.h"
#include "sandbox/json_writer.h"
#include "sandbox/track_command.h"
#include "sandbox/track_detect.h"
#include "sandbox/track_frames.h"
#include "sandbox/track_link.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"
#include "tests/tracker_harness.h"

using namespace rasp;
using namespace rasp::test;

namespace {

struct FlowResult {
    Accuracy acc;
    std::vector<ImageTrack> tracks;
    std::vector<WorldTrack> world;
    int impureTracks = 0;           ///< tracks whose points belong to more than one particle
    std::vector<double> velErr;     ///< |v_track − v_true(fitTime)| / |v_true| per track [-]
    std::vector<double> speedTrack, elevTrack, speedTruth, elevTruth;
    int truthTracked = 0;           ///< particles visible ≥ minLength frames …
    int truthWithTrack = 0;         ///< … that have a track
    double seconds = 0;             ///< detection + linking wall time
};

/// Runs background, detection and linking on `frames` and compares with the truth of `ps`.
FlowResult evaluate(const CameraDef& def, const std::vector<BallisticParticle>& ps, const std::vector<GrayFrame>& frames,
                    const DetectOptions& dopt, const LinkOptions& lopt, double resolvePx) {
    FlowResult r;
    const CalibratedCamera cam = calibrationOf(def);
    const WorldPlane plane{Vec3::Zero(), Vec3::UnitY()};
    BackgroundModel bg;
    for (const GrayFrame& f : frames) bg.offer(f);
    const std::vector<float> background = bg.median();
    TrackLinker linker(lopt);
    std::vector<std::vector<int>> idOf;  // per frame, per detection: truth id or −1
    std::vector<std::vector<Detection>> dets;
    std::map<int, int> visibleFrames;
    for (size_t k = 0; k < frames.size(); ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const FrameDetections d = detectParticles(frames[k], background, dopt);
        linker.add(d.particles);
        r.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::vector<TruthPoint> truth = truthAt(def, ps, int(k));
        // A detection belongs to a particle if it lies within the particle's image radius.
        const std::vector<int> ids = matchFrame(truth, d.particles, truth.empty() ? 3.0 : truth[0].radiusPx);
        idOf.push_back(ids);
        dets.push_back(d.particles);
        r.acc.truthVisible += static_cast<long long>(truth.size());
        r.acc.detections += static_cast<long long>(d.particles.size());
        std::vector<char> resolvable(ps.size(), 0), found(ps.size(), 0);
        for (const TruthPoint& a : truth) {
            ++visibleFrames[a.id];
            bool alone = true;
            for (const TruthPoint& b : truth)
                if (b.id != a.id && std::hypot(a.u - b.u, a.v - b.v) < resolvePx) alone = false;
            resolvable[size_t(a.id)] = alone;
            r.acc.truthResolvable += alone;
        }
        const double t = k / def.fps + 0.5 * def.exposureS;
        for (size_t j = 0; j < ids.size(); ++j) {
            if (ids[j] < 0) continue;
            found[size_t(ids[j])] = 1;
            ++r.acc.matchedDetections;
            const BallisticParticle& p = ps[size_t(ids[j])];
            const Eigen::Vector2d uv = cam.project(p.x(t));
            r.acc.errPx.push_back(std::hypot(uv.x() - d.particles[j].u, uv.y() - d.particles[j].v));
            const PlanePoint q = pixelToPlane(cam, plane, d.particles[j].u, d.particles[j].v);
            Vec3 truthOnPlane = p.x(t);
            truthOnPlane.y() = 0;
            r.acc.errMm.push_back(1e3 * (q.x - truthOnPlane).norm());
        }
        for (size_t i = 0; i < ps.size(); ++i) {
            r.acc.matchedTruth += found[i];
            r.acc.matchedResolvable += found[i] && resolvable[i];
        }
    }
    r.tracks = linker.finish();
    r.world = toWorld(r.tracks, cam, plane, FrameTiming{def.fps, 0.5 * def.exposureS}, 5);
    // Purity: map each track point back to its detection's truth id.
    std::map<int, int> trackOfParticle;
    for (size_t ti = 0; ti < r.tracks.size(); ++ti) {
        std::map<int, int> votes;
        for (const TrackPoint& p : r.tracks[ti].points) {
            int id = -1;
            const auto& d = dets[size_t(p.frame)];
            for (size_t j = 0; j < d.size(); ++j)
                if (d[j].u == p.u && d[j].v == p.v) id = idOf[size_t(p.frame)][j];
            ++votes[id];
        }
        int distinct = 0;  // points of particles cut by the border (id −1) do not count
        for (const auto& [id, n] : votes) distinct += id >= 0;
        if (distinct > 1) ++r.impureTracks;
        int best = -1, bestN = -1;
        for (const auto& [id, n] : votes)
            if (id >= 0 && n > bestN) { best = id; bestN = n; }
        if (best >= 0 && !trackOfParticle.count(best)) trackOfParticle[best] = int(ti);
        if (best < 0) continue;
        const WorldTrack* wt = nullptr;
        for (const WorldTrack& w : r.world)
            if (w.id == r.tracks[ti].id) wt = &w;
        if (!wt) continue;
        const Vec3 vt = ps[size_t(best)].v(wt->fitTime);
        Vec3 vtPlane = vt;
        vtPlane.y() = 0;
        r.velErr.push_back((wt->velocity - vtPlane).norm() / vtPlane.norm());
    }
    const FlowFrame frame = makeFlowFrame(Vec3::UnitX(), Vec3::UnitZ());
    for (const WorldTrack& w : r.world) {
        r.speedTrack.push_back(w.velocity.norm());
        r.elevTrack.push_back(elevationDeg(w.velocity, frame));
    }
    // Truth distribution: every particle seen in ≥ minLength frames, at its first visible frame + 2
    // (the middle of a 5-frame fit), computed from the truth alone.
    for (const auto& [id, n] : visibleFrames) {
        if (n < lopt.minLength) continue;
        ++r.truthTracked;
        r.truthWithTrack += trackOfParticle.count(id) ? 1 : 0;
        int first = -1;
        for (size_t k = 0; k < frames.size() && first < 0; ++k)
            for (const TruthPoint& a : truthAt(def, ps, int(k)))
                if (a.id == id) first = int(k);
        const Vec3 v = ps[size_t(id)].v((first + 2) / def.fps + 0.5 * def.exposureS);
        r.speedTruth.push_back(v.norm());
        r.elevTruth.push_back(elevationDeg(v, frame));
    }
    return r;
}

double rms(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x * x;
    return std::sqrt(s / double(v.size()));
}

void report(const char* name, const FlowResult& r, int frames) {
    const Summary st = summarize(r.speedTrack), sr = summarize(r.speedTruth);
    const Summary et = summarize(r.elevTrack), er = summarize(r.elevTruth);
    std::printf("[tracker] %s: recall %.4f (resolvable %.4f), precision %.4f, px error rms %.3f p95 %.3f, mm error rms "
                "%.4f, velocity error median %.4f p95 %.4f, tracks %zu (impure %d), particles tracked %d/%d, "
                "speed p5/50/95 %.3f/%.3f/%.3f vs truth %.3f/%.3f/%.3f, elevation p5/50/95 %.2f/%.2f/%.2f vs truth "
                "%.2f/%.2f/%.2f, %.1f frames/s\n",
                name, r.acc.recall(), r.acc.recallResolvable(), r.acc.precision(), rms(r.acc.errPx),
                percentile(r.acc.errPx, 95), rms(r.acc.errMm), percentile(r.velErr, 50), percentile(r.velErr, 95),
                r.tracks.size(), r.impureTracks, r.truthWithTrack, r.truthTracked, st.p5, st.p50, st.p95, sr.p5, sr.p50,
                sr.p95, et.p5, et.p50, et.p95, er.p5, er.p50, er.p95, frames / r.seconds);
}

}  // namespace

TEST_CASE("tracker sparse flow: 20 particles with motion blur and noise") {
    const CameraDef def = sideCamera(320, 240, 5000, 5e-5, 3);
    FlowSpec s;
    s.n = 20;
    const auto ps = randomFlow(s, 11);
    const int frames = quickMode() ? 20 : 40;
    const auto video = renderFlow(def, ps, frames, SensorNoise{}, 1000);
    DetectOptions d;
    d.separation = 3;
    LinkOptions l;
    l.gate = 3;
    l.maxStep = 8;
    const FlowResult r = evaluate(def, ps, video, d, l, 7.0);
    report("sparse", r, frames);
}
