// The particle tracker (sandbox track, docs/tracker.md) proved on footage whose truth we know: our own
// renders of spheres in ballistic flight, with motion blur and sensor noise. The truth is the exact
// ballistic state (x0 + v0 t + ½ g t²), independent of everything the tracker computes; the tolerances
// are stated at each check with the reasoning behind them.
#include <doctest/doctest.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "sandbox/cli/command_line.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "sandbox/core/subprocess.h"
#include "sandbox/track/track_command.h"
#include "sandbox/track/track_detect.h"
#include "sandbox/track/track_frames.h"
#include "sandbox/track/track_link.h"
#include "sandbox/track/track_step.h"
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
    double cpuSeconds = 0;          ///< … and process CPU time (less sensitive to a shared machine's load)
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
        const std::clock_t c0 = std::clock();
        const FrameDetections d = detectParticles(frames[k], background, dopt);
        linker.add(d.particles);
        r.cpuSeconds += double(std::clock() - c0) / CLOCKS_PER_SEC;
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
        int best = -1, bestN = -1, points = 0;
        for (const auto& [id, n] : votes) {
            if (id < 0) continue;  // points of particles cut by the border (no truth) do not count
            points += n;
            if (n > bestN) { best = id; bestN = n; }
        }
        // Impure = more than 2 points of other particles: a swap of identities or a track that jumps.
        // (Where two images merge at a crossing, the one merged detection is matched to only one of the
        // two particles, so a correct track through it can show a point or two of the other.)
        if (points - bestN > 2) ++r.impureTracks;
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
    std::printf("[tracker] %s: %.1f particles in view per frame, recall %.4f (resolvable %.4f), precision %.4f, px error median %.3f rms %.3f p95 %.3f, mm error rms "
                "%.4f, velocity error median %.4f p95 %.4f, tracks %zu (impure %d), particles tracked %d/%d, "
                "speed p5/50/95 %.3f/%.3f/%.3f vs truth %.3f/%.3f/%.3f, elevation p5/50/95 %.2f/%.2f/%.2f vs truth "
                "%.2f/%.2f/%.2f, %.1f frames/s (%.1f per CPU second)\n",
                name, double(r.acc.truthVisible) / frames, r.acc.recall(), r.acc.recallResolvable(), r.acc.precision(), percentile(r.acc.errPx, 50), rms(r.acc.errPx),
                percentile(r.acc.errPx, 95), rms(r.acc.errMm), percentile(r.velErr, 50), percentile(r.velErr, 95),
                r.tracks.size(), r.impureTracks, r.truthWithTrack, r.truthTracked, st.p5, st.p50, st.p95, sr.p5, sr.p50,
                sr.p95, et.p5, et.p50, et.p95, er.p5, er.p50, er.p95, frames / r.seconds, frames / r.cpuSeconds);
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
    // Isolated spheres at a contrast of ~190 grey levels over noise σ ≈ 2–8: every one is found, nothing else.
    CHECK(r.acc.recall() >= 0.99);
    CHECK(r.acc.precision() >= 0.99);
    // render/README.md: the rendered sphere's centroid lies within 0.19 px of its projected centre; noise
    // moves a weighted centroid of ~40 px by ≪ 0.1 px. 0.2 px = 0.033 mm at 0.167 mm/px.
    CHECK(rms(r.acc.errPx) <= 0.2);
    CHECK(rms(r.acc.errMm) <= 0.035);
    // Velocity from 5 points 0.2 ms apart: σ_v = σ_x / sqrt(Σ(t−t̄)²) ≈ 0.1 px · 0.167 mm / 0.63 ms
    // ≈ 0.03 m/s ≈ 1 % of 3 m/s; the fit has no gravity bias (sandbox/track/track_metrics.h). Allow 2 % median, 5 % p95.
    CHECK(percentile(r.velErr, 50) <= 0.02);
    CHECK(percentile(r.velErr, 95) <= 0.05);
    // One track per particle, none mixing two particles (sparse: no crossings closer than 7 px matter).
    CHECK(r.impureTracks == 0);
    CHECK(r.truthWithTrack == r.truthTracked);
    CHECK(r.tracks.size() == size_t(r.truthTracked));
    // The metric distributions (the study's Figure 10 comparison): 1 % of speed, 1 deg of elevation.
    const Summary st = summarize(r.speedTrack), sr = summarize(r.speedTruth);
    const Summary et = summarize(r.elevTrack), er = summarize(r.elevTruth);
    CHECK(st.p50 == doctest::Approx(sr.p50).epsilon(0.01));
    CHECK(st.p5 == doctest::Approx(sr.p5).epsilon(0.01));
    CHECK(st.p95 == doctest::Approx(sr.p95).epsilon(0.01));
    CHECK(std::abs(et.p50 - er.p50) <= 1.0);
    CHECK(std::abs(et.p5 - er.p5) <= 1.0);
    CHECK(std::abs(et.p95 - er.p95) <= 1.0);

    // The simulation's counting rule on the tracks: the first crossing of the surface x = 0 in +x
    // (sandbox/output/flow_metrics.h). Truth: particle i crosses at t_c = −x0/vx (vx is constant in flight),
    // where it is at x(t_c); a track counts it if the particle is in view in the frames on both sides.
    const WorldPlane surface{Vec3::Zero(), Vec3::UnitX()};
    const std::vector<WorldTrack> crossing = atSurfaceCrossing(r.world, surface, nullptr, 5);
    int expected = 0;
    const double half = 0.5 * def.exposureS;
    for (size_t i = 0; i < ps.size(); ++i) {
        const double tc = -ps[i].x0.x() / ps[i].v0.x();
        const int k1 = int(std::ceil((tc - half) * def.fps));  // first frame after the crossing
        bool before = false, after = false;
        for (const TruthPoint& t : truthAt(def, ps, k1 - 1)) before = before || t.id == int(i);
        for (const TruthPoint& t : truthAt(def, ps, k1)) after = after || t.id == int(i);
        expected += before && after && k1 >= 1 && k1 < frames;
    }
    CHECK(expected >= 5);
    CHECK(int(crossing.size()) == expected);
    for (const WorldTrack& c : crossing) {
        CHECK(std::abs(c.fitPosition.x()) < 1e-12);
        // The particle it belongs to: the one whose truth passes nearest the crossing point.
        double best = 1e9;
        size_t who = 0;
        for (size_t i = 0; i < ps.size(); ++i) {
            const double tc = -ps[i].x0.x() / ps[i].v0.x();
            const double dz = std::abs(ps[i].x(tc).z() - c.fitPosition.z());
            if (dz < best) { best = dz; who = i; }
        }
        // Linear interpolation between frames 0.2 ms apart on a parabola: chord error ≤ g Δt²/8 ≈ 0.05 µm,
        // plus the centroid error (≤ 0.2 px = 0.033 mm).
        CHECK(best < 0.05e-3);
        const Vec3 vt = ps[who].v(c.fitTime);
        CHECK((c.velocity - vt).norm() / vt.norm() < 0.02);
    }
}

TEST_CASE("tracker dense flow: 440 particles overlapping in the image") {
    const CameraDef def = sideCamera(640, 480, 5000, 5e-5, 3);
    FlowSpec s;
    s.n = quickMode() ? 200 : 440;
    s.radius = 0.5e-3;  // 6 px at 0.083 mm/px
    s.depth = 1.5e-3;   // ±1.5 mm about the plane: overlapping images at different depths
    s.elevLo = 0;
    s.elevHi = 45;
    s.xLo = -0.045;
    s.xHi = 0.02;
    const auto ps = randomFlow(s, 12);
    const int frames = quickMode() ? 12 : 30;
    const auto video = renderFlow(def, ps, frames, SensorNoise{}, 2000);
    DetectOptions d;
    d.separation = 5;
    LinkOptions l;
    l.gate = 2.5;
    l.maxStep = 12;
    l.maxGap = 4;
    const FlowResult r = evaluate(def, ps, video, d, l, 12.0);
    report("dense", r, frames);
    // Particles whose images overlap by more than the detector can resolve (centres < 12 px = one
    // diameter apart) are partly hidden; recall is stated for the resolvable ones and overall.
    CHECK(r.acc.recallResolvable() >= 0.97);
    CHECK(r.acc.recall() >= 0.90);
    CHECK(r.acc.precision() >= 0.98);
    // Isolated particles as in the sparse case; a partly hidden sphere's visible part has its centroid
    // displaced towards the uncovered side by up to a radius (6 px), which the rms carries.
    CHECK(percentile(r.acc.errPx, 50) <= 0.2);
    CHECK(rms(r.acc.errPx) <= 0.8);
    CHECK(percentile(r.velErr, 50) <= 0.02);
    // Linking through overlaps: nearly every particle has a track, few are cut in pieces or mixed.
    CHECK(double(r.truthWithTrack) >= 0.97 * r.truthTracked);
    CHECK(double(r.tracks.size()) <= 1.25 * r.truthTracked);
    CHECK(double(r.impureTracks) <= 0.05 * double(r.tracks.size()));
    // Distributions: 2 % of speed at the median, 3 % at p5/p95; 1.5 deg of elevation.
    const Summary st = summarize(r.speedTrack), sr = summarize(r.speedTruth);
    const Summary et = summarize(r.elevTrack), er = summarize(r.elevTruth);
    CHECK(st.p50 == doctest::Approx(sr.p50).epsilon(0.02));
    CHECK(st.p5 == doctest::Approx(sr.p5).epsilon(0.03));
    CHECK(st.p95 == doctest::Approx(sr.p95).epsilon(0.03));
    CHECK(std::abs(et.p50 - er.p50) <= 1.5);
    CHECK(std::abs(et.p5 - er.p5) <= 1.5);
    CHECK(std::abs(et.p95 - er.p95) <= 1.5);
}

TEST_CASE("tracker crossing particles keep their identities") {
    // Two pairs whose paths cross in the image (at 53° and at 19°), 1 mm apart in depth so that one passes
    // in front of the other; they enter the view from the left (appear) and some leave it (disappear).
    const CameraDef def = sideCamera(320, 240, 5000, 5e-5, 3);
    std::vector<BallisticParticle> ps(4);
    // Crossing when z_a = z_b: at t = 0.02 m / (2 · 1.5 m/s) = 6.7 ms (frame 33) and 0.01 / 1.0 = 10 ms
    // (frame 50); gravity acts on both alike.
    ps[0] = {Vec3(-0.030, -1e-3, -0.010), Vec3(3.0, 0, 1.5), 0.6e-3};
    ps[1] = {Vec3(-0.030, 1e-3, 0.010), Vec3(3.0, 0, -1.5), 0.6e-3};
    ps[2] = {Vec3(-0.040, -1e-3, 0.000), Vec3(3.5, 0, 0.5), 0.6e-3};
    ps[3] = {Vec3(-0.040, 1e-3, 0.010), Vec3(3.5, 0, -0.5), 0.6e-3};
    const int frames = 64;
    const auto video = renderFlow(def, ps, frames, SensorNoise{}, 3000);
    DetectOptions d;
    d.separation = 3;
    LinkOptions l;
    l.gate = 3;
    l.maxStep = 8;
    const FlowResult r = evaluate(def, ps, video, d, l, 7.0);
    report("crossing", r, frames);
    CHECK(r.impureTracks == 0);
    CHECK(r.tracks.size() == 4);
    CHECK(r.truthWithTrack == 4);
    // Each track spans its particle's time in view (within the frames its image was merged with the other's).
    std::map<int, int> visible;
    for (int k = 0; k < frames; ++k)
        for (const TruthPoint& t : truthAt(def, ps, k)) ++visible[t.id];
    size_t points = 0;
    for (const ImageTrack& t : r.tracks) points += t.points.size();
    int visibleTotal = 0;
    for (const auto& [id, n] : visible) visibleTotal += n;
    CHECK(double(points) >= 0.95 * visibleTotal);
}

TEST_CASE("tracker linking: merged detections at a crossing, gaps, appearing and disappearing") {
    // Synthetic detections, no images: A moves (+2, +1) px/frame, B (+2, −1) px/frame; they meet at
    // frame 10, where one merged detection at their midpoint stands for both during frames 9–11.
    LinkOptions o;
    o.gate = 2;
    o.maxStep = 5;
    o.maxGap = 3;
    TrackLinker linker(o);
    auto at = [](double u, double v) { Detection d; d.u = u; d.v = v; d.area = 20; return d; };
    for (int k = 0; k < 25; ++k) {
        std::vector<Detection> det;
        const double ua = 10 + 2 * k, va = 20 + 1 * k, ub = 10 + 2 * k, vb = 40 - 1 * k;
        if (k >= 9 && k <= 11) det.push_back(at(0.5 * (ua + ub), 0.5 * (va + vb)));
        else {
            det.push_back(at(ua, va));
            det.push_back(at(ub, vb));
        }
        if (k <= 6) det.push_back(at(200 - 3 * k, 100));   // C: disappears after frame 6
        if (k >= 15) det.push_back(at(100, 150 + 2 * k));  // D: appears at frame 15, far from C
        linker.add(det);
    }
    const std::vector<ImageTrack> tracks = linker.finish();
    REQUIRE(tracks.size() == 4);
    int crossing = 0;
    for (const ImageTrack& t : tracks) {
        const TrackPoint& a = t.points.front();
        const TrackPoint& b = t.points.back();
        if (a.u == 10 && b.frame == 24) {
            // A or B: its end point continues the line it started on (no swap at the crossing).
            const double slope = (b.v - a.v) / (b.frame - a.frame);
            CHECK(std::abs(std::abs(slope) - 1.0) < 1e-9);
            CHECK(t.points.size() >= 22);  // 25 frames minus at most the 3 merged ones
            ++crossing;
        }
    }
    CHECK(crossing == 2);
    CHECK(tracks[2].points.size() == 7);  // C, then D (birth order), not joined across 8 frames and 100 px
    CHECK(tracks[3].points.front().frame == 15);
}

TEST_CASE("tracker calibration: the renderer's file, a plain variant, distortion, errors") {
    const CameraDef def = sideCamera(320, 240, 5000, 0, 1);
    const PinholeCamera pin = PinholeCamera::fromDef(def);
    const CalibratedCamera cam = parseCameraCalibration(pin.calibrationYaml(), "side.yaml");
    CHECK(cam.width == 320);
    CHECK(cam.height == 240);
    // Read back bit-identically (17 significant digits, render/camera/camera.h).
    CHECK(cam.K == pin.cameraMatrix());
    CHECK(cam.R == pin.R);
    CHECK(cam.t == pin.t);
    // Back-projection inverts the renderer's projection on the plane: world points on y = 0 → pixel
    // (PinholeCamera::project) → plane point (pixelToPlane), to rounding.
    const WorldPlane plane{Vec3::Zero(), Vec3::UnitY()};
    for (const Vec3& x : {Vec3(0.01, 0, 0.005), Vec3(-0.02, 0, -0.015), Vec3(0.025, 0, 0.018)}) {
        const PixelProjection p = pin.project(x);
        const PlanePoint q = pixelToPlane(cam, plane, p.u, p.v);
        REQUIRE(q.ok);
        CHECK((q.x - x).norm() < 1e-12);
    }
    // An oblique plane through a point: same property.
    const WorldPlane oblique{Vec3(0, 0.01, 0), Vec3(0.3, 1, 0.2).normalized()};
    const Vec3 xo = Vec3(0.004, 0, 0.003) + Vec3(0, 0.01, 0) - Vec3(0.3, 1, 0.2).normalized() *
                    Vec3(0.004, 0, 0.003).dot(Vec3(0.3, 1, 0.2).normalized());
    const PixelProjection po = pin.project(xo);
    CHECK((pixelToPlane(cam, oblique, po.u, po.v).x - xo).norm() < 1e-12);

    // Plain YAML: nested rows, rvec instead of the rotation matrix, 4 distortion coefficients.
    const std::string plain =
        "image_width: 640\nimage_height: 480\n"
        "camera_matrix: [[800, 0, 319.5], [0, 800, 239.5], [0, 0, 1]]\n"
        "distortion_coefficients: [0.1, 0, 0, 0]\n"
        "rvec: [0, 0, 0]\n"
        "translation_vector: [0, 0, 0.5]\n";
    const CalibratedCamera c2 = parseCameraCalibration(plain, "plain.yaml");
    CHECK(c2.R == Mat3::Identity());
    CHECK(c2.distortion[0] == 0.1);
    // Brown–Conrady radial term on the x axis (OpenCV calib3d): x_d = x (1 + k1 x²). The point
    // (0.1, 0, 0.5) has x = 0.1/(0.5 + 0.5) = 0.1 → x_d = 0.1001, u = 800 · 0.1001 + 319.5.
    const Eigen::Vector2d uv = c2.project(Vec3(0.1, 0, 0.5));
    CHECK(uv.x() == doctest::Approx(800 * 0.1001 + 319.5).epsilon(1e-12));
    // Undistortion inverts it (fixed-point iteration, 20 steps), also off axis.
    const Vec3 xw(0.12, -0.08, 0.4);
    const Eigen::Vector2d pd = c2.project(xw);
    const Eigen::Vector2d nrm = c2.normalised(pd.x(), pd.y());
    CHECK(nrm.x() == doctest::Approx(0.12 / 0.9).epsilon(1e-9));
    CHECK(nrm.y() == doctest::Approx(-0.08 / 0.9).epsilon(1e-9));

    // Errors name the file, line and key.
    auto message = [](const std::string& text) {
        try {
            parseCameraCalibration(text, "bad.yaml");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string typo = message("image_width: 640\nimage_height: 480\ncamera_matrx: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n");
    CHECK(typo.find("bad.yaml:3") != std::string::npos);
    CHECK(typo.find("camera_matrx") != std::string::npos);
    const std::string shape = message("image_width: 640\nimage_height: 480\ncamera_matrix: [1, 0, 0]\n"
                                      "rvec: [0, 0, 0]\ntranslation_vector: [0, 0, 1]\n");
    CHECK(shape.find("bad.yaml:3") != std::string::npos);
    CHECK(shape.find("3 x 3") != std::string::npos);
    const std::string notRot = message("image_width: 640\nimage_height: 480\n"
                                       "camera_matrix: [800, 0, 320, 0, 800, 240, 0, 0, 1]\n"
                                       "rotation_matrix: [2, 0, 0, 0, 1, 0, 0, 0, 1]\ntranslation_vector: [0, 0, 1]\n");
    CHECK(notRot.find("rotation_matrix") != std::string::npos);
    CHECK(notRot.find("orthonormal") != std::string::npos);
    CHECK_THROWS_AS(parsePlaneOption("--plane", "0,0,0,0,0,0"), InputError);
    CHECK(parsePlaneOption("--plane-z", "0.01").normal == Vec3::UnitZ());
    CHECK(parsePlaneOption("--surface-z", "0.038").point == Vec3(0, 0, 0.038));
    CHECK_THROWS_AS(parsePlaneOption("--plane-y", "0,1"), InputError);
}

namespace {

/// The sparse flow's frames as PNGs plus the renderer's calibration file, as `sandbox run` writes them.
struct FootageDir {
    CameraDef def = sideCamera(320, 240, 5000, 5e-5, 3);
    std::vector<BallisticParticle> ps;
    std::string dir, calibration;
    FootageDir(const TempDir& tmp, int frames) {
        FlowSpec s;
        s.n = 20;
        ps = randomFlow(s, 11);
        std::vector<Image> rgb;
        renderFlow(def, ps, frames, SensorNoise{}, 1000, &rgb);
        dir = tmp / "frames";
        std::filesystem::create_directories(dir);
        char name[64];
        for (size_t k = 0; k < rgb.size(); ++k) {
            std::snprintf(name, sizeof name, "/frame_%06zu.png", k);
            writePng(rgb[k], dir + name);
        }
        calibration = dir + "/calibration.yaml";
        PinholeCamera::fromDef(def).writeCalibrationFile(calibration);
    }
    std::vector<std::string> args(const std::string& input, const std::string& out) const {
        return {input, "--camera", calibration, "-o", out, "--fps", "5000", "--exposure-s", "5e-5", "--plane-y", "0",
                "--separation", "3", "--gate", "3", "--max-step", "8", "--quiet"};
    }
};

/// `sandbox track ARGS...` as the program runs it: the command line parsed (a refusal is thrown as an
/// InputError carrying its message), then the command.
int trackCommand(const std::vector<std::string>& args) {
    std::vector<std::string> words = {"track"};
    words.insert(words.end(), args.begin(), args.end());
    rasp::cli::CommandLine cl;
    const rasp::cli::ParseOutcome p = rasp::cli::parseCommandLine(words, cl);
    if (!p.run) throw InputError(p.error);
    return rasp::trackCommand(cl.track);
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        rows.push_back(cells);
    }
    return rows;
}

}  // namespace

TEST_CASE("tracker command: PNG frames to tracks.csv, metrics.json and overlay, deterministic") {
    TempDir tmp("tracker_cmd");
    const int frames = quickMode() ? 15 : 30;
    const FootageDir f(tmp, frames);
    const std::string out = tmp / "out";
    REQUIRE(trackCommand(f.args(f.dir, out)) == 0);

    // tracks.csv: the flow_tracks format (track,t,x,y,z; SI; time increasing within a track), on the plane.
    const auto rows = readCsv(out + "/tracks.csv");
    REQUIRE(rows.size() > 1);
    CHECK(rows[0] == std::vector<std::string>{"track", "t", "x", "y", "z"});
    std::map<int, double> lastT;
    std::set<int> ids;
    for (size_t k = 1; k < rows.size(); ++k) {
        REQUIRE(rows[k].size() == 5);
        const int id = std::stoi(rows[k][0]);
        const double t = std::stod(rows[k][1]);
        if (lastT.count(id)) CHECK(t > lastT[id]);
        lastT[id] = t;
        ids.insert(id);
        CHECK(std::abs(std::stod(rows[k][3])) < 1e-12);  // y on the plane y = 0
        // Frame times: k / fps + exposure / 2.
        const double frame = (t - 2.5e-5) * 5000;
        CHECK(std::abs(frame - std::round(frame)) < 1e-6);
    }
    // metrics.json: a run's schema (what compare reads), the tracker's block, azimuth unobservable here.
    const Json m = readJsonFile(out + "/metrics.json");
    CHECK(m["source"].get<std::string>() == "tracker");
    CHECK(m["cuttings"]["count"].get<int64_t>() == int64_t(ids.size()));
    // One track per particle in view for at least 3 frames (the sparse proof's result, through the command).
    std::map<int, int> seen;
    for (int k = 0; k < frames; ++k)
        for (const TruthPoint& t : truthAt(f.def, f.ps, k)) ++seen[t.id];
    size_t inView = 0;
    for (const auto& [id, n] : seen) inView += n >= 3;
    CHECK(ids.size() == inView);
    CHECK(m["metrics"]["speed"]["unit"].get<std::string>() == "m/s");
    CHECK(m["metrics"]["elevation"]["observable"].get<bool>());
    CHECK_FALSE(m["metrics"]["azimuth"]["observable"].get<bool>());
    CHECK(m["metrics"]["speed"]["histogram"]["counts"].size() == 30);
    CHECK(m["tracking"]["frames"].get<int64_t>() == frames);
    // The median speed is the truth's (the proof tests bound the error; here: the command's plumbing,
    // frame time and pixel-to-metre mapping included): within 1 %.
    std::vector<double> truthSpeed;
    for (const BallisticParticle& p : f.ps) truthSpeed.push_back(p.v0.norm());
    const auto mrows = readCsv(out + "/metrics.csv");
    CHECK(mrows[0] == std::vector<std::string>{"id", "time", "x", "y", "z", "vx", "vy", "vz", "speed", "elevation_deg",
                                               "azimuth_deg", "mass", "detected_by", "fate"});
    std::vector<double> speed;
    for (size_t k = 1; k < mrows.size(); ++k) speed.push_back(std::stod(mrows[k][8]));
    CHECK(m["metrics"]["speed"]["percentiles"]["50"].get<double>() == doctest::Approx(percentile(speed, 50)));
    CHECK(std::filesystem::file_size(out + "/overlay.mp4") > 1000);
    // Same input, same bytes.
    const std::string out2 = tmp / "out2";
    REQUIRE(trackCommand(f.args(f.dir, out2)) == 0);
    for (const char* file : {"tracks.csv", "metrics.json", "metrics.csv", "detections.csv"})
        CHECK_MESSAGE(slurp(out + "/" + file) == slurp(out2 + "/" + file), file);
}

TEST_CASE("tracker command: an MP4 decoded through ffmpeg gives the tracks of its PNG frames") {
    if (quickMode()) return;  // an ffmpeg encode and decode: not in the sanitizer build
    TempDir tmp("tracker_mp4");
    const FootageDir f(tmp, 30);
    const std::string mp4 = tmp / "clip.mp4";
    // Lossy H.264 as a camera's recording would be (yuv420p, crf 18).
    REQUIRE(runProgram({"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", "30", "-i",
                        f.dir + "/frame_%06d.png", "-c:v", "libx264", "-threads", "1", "-crf", "18", "-pix_fmt", "yuv420p",
                        mp4})
                .ok());
    // H.264 ringing leaves specks of 3–4 px just above the threshold next to bright particles (the
    // particles cover ~45 px): --min-area 10 drops them, for both inputs alike.
    std::vector<std::string> a = f.args(f.dir, tmp / "png");
    a.insert(a.end(), {"--min-area", "10", "--no-overlay"});
    REQUIRE(trackCommand(a) == 0);
    a = f.args(mp4, tmp / "mp4");
    a.insert(a.end(), {"--min-area", "10", "--no-overlay"});
    REQUIRE(trackCommand(a) == 0);
    const Json p = readJsonFile(tmp / "png/metrics.json"), v = readJsonFile(tmp / "mp4/metrics.json");
    CHECK(v["tracking"]["frames"].get<int64_t>() == 30);
    CHECK(v["cuttings"]["count"].get<int64_t>() == p["cuttings"]["count"].get<int64_t>());
    // Compression noise moves the centroids by ~0.1 px: speeds agree to 1 %, elevations to 1 deg.
    CHECK(v["metrics"]["speed"]["percentiles"]["50"].get<double>() ==
          doctest::Approx(p["metrics"]["speed"]["percentiles"]["50"].get<double>()).epsilon(0.01));
    CHECK(std::abs(v["metrics"]["elevation"]["percentiles"]["50"].get<double>() -
                   p["metrics"]["elevation"]["percentiles"]["50"].get<double>()) < 1.0);
}

TEST_CASE("tracker command: bad input is named") {
    TempDir tmp("tracker_bad");
    const FootageDir f(tmp, 3);
    auto message = [](const std::vector<std::string>& args) {
        try {
            trackCommand(args);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    std::vector<std::string> noPlane = {f.dir, "--camera", f.calibration, "-o", tmp / "o", "--fps", "5000"};
    CHECK(message(noPlane).find("plane") != std::string::npos);
    std::vector<std::string> noFps = {f.dir, "--camera", f.calibration, "-o", tmp / "o", "--plane-y", "0"};
    CHECK(message(noFps).find("--fps") != std::string::npos);
    std::vector<std::string> unknown = f.args(f.dir, tmp / "o");
    unknown.push_back("--gat");
    CHECK(message(unknown).find("--gat") != std::string::npos);
    // A calibration for another image size.
    CameraDef other = f.def;
    other.width = 640;
    PinholeCamera::fromDef(other).writeCalibrationFile(tmp / "other.yaml");
    std::vector<std::string> size = f.args(f.dir, tmp / "o");
    size[2] = tmp / "other.yaml";
    const std::string sizeMsg = message(size);
    CHECK(sizeMsg.find("320 x 240") != std::string::npos);
    CHECK(sizeMsg.find("640 x 240") != std::string::npos);
    CHECK(message(f.args(tmp / "missing", tmp / "o")).find("does not exist") != std::string::npos);
}

TEST_CASE("tracker benchmark" * doctest::skip()) {
    // Run by hand: rasp_tests -tc='tracker benchmark' --no-skip. Detection + linking at the side camera's
    // 960 × 720 (scenes/dual_rasp.yaml), a dense flow of 900 particles, 60 frames.
    CameraDef def = sideCamera(960, 720, 5000, 5e-5, 1);
    FlowSpec s;
    s.n = 900;
    s.radius = 0.5e-3;
    s.depth = 1.5e-3;
    s.xLo = -0.05;
    s.xHi = 0.03;
    const auto ps = randomFlow(s, 13);
    const auto video = renderFlow(def, ps, 60, SensorNoise{}, 4000);
    DetectOptions d;
    d.separation = 7;
    LinkOptions l;
    l.gate = 3;
    l.maxStep = 16;
    const FlowResult r = evaluate(def, ps, video, d, l, 18.0);
    report("benchmark 960x720", r, 60);
}

TEST_CASE("tracker detection: polarity, region of interest and border") {
    // A flat background of 100 with a bright disc (160) centred on a pixel centre and a dark one (40)
    // centred on a pixel corner: both pixel sets are symmetric about their centres, so the weighted
    // centroid of a uniform disc is exactly its centre.
    GrayFrame f;
    f.width = 100;
    f.height = 60;
    f.pixels.assign(size_t(f.width) * f.height, 100);
    auto disc = [&](double cu, double cv, double r, uint8_t value) {
        for (int j = 0; j < f.height; ++j)
            for (int i = 0; i < f.width; ++i)
                if ((i - cu) * (i - cu) + (j - cv) * (j - cv) <= r * r) f.pixels[size_t(j) * f.width + i] = value;
    };
    disc(20, 30, 5, 160);
    disc(60.5, 30.5, 5, 40);
    disc(99, 10, 4, 160);  // cut by the right border
    const std::vector<float> background(f.pixels.size(), 100.0f);
    DetectOptions o;
    o.threshold = 20;
    const FrameDetections bright = detectParticles(f, background, o);
    REQUIRE(bright.particles.size() == 1);  // the dark disc is not bright; the border disc is dropped
    CHECK(bright.particles[0].u == doctest::Approx(20.0).epsilon(1e-12));
    CHECK(bright.particles[0].v == doctest::Approx(30.0).epsilon(1e-12));
    o.polarity = DetectOptions::Polarity::Dark;
    const FrameDetections dark = detectParticles(f, background, o);
    REQUIRE(dark.particles.size() == 1);
    CHECK(dark.particles[0].u == doctest::Approx(60.5).epsilon(1e-12));
    CHECK(dark.particles[0].v == doctest::Approx(30.5).epsilon(1e-12));
    o.polarity = DetectOptions::Polarity::Both;
    CHECK(detectParticles(f, background, o).particles.size() == 2);
    o.rejectEdge = false;
    CHECK(detectParticles(f, background, o).particles.size() == 3);
    // A region of interest that holds only the dark disc; its border cuts the bright one.
    o.rejectEdge = true;
    o.roi[0] = 22;
    o.roi[1] = 0;
    o.roi[2] = 80;
    o.roi[3] = 60;
    const FrameDetections roi = detectParticles(f, background, o);
    REQUIRE(roi.particles.size() == 1);
    CHECK(roi.particles[0].u == doctest::Approx(60.5).epsilon(1e-12));
    // The background median ignores what passes: a disc in 2 of 5 frames leaves the median at 100.
    BackgroundModel bg(5);
    GrayFrame empty = f;
    empty.pixels.assign(empty.pixels.size(), 100);
    for (int k = 0; k < 5; ++k) bg.offer(k < 2 ? f : empty);
    const std::vector<float> med = bg.median();
    CHECK(*std::min_element(med.begin(), med.end()) == 100.0f);
    CHECK(*std::max_element(med.begin(), med.end()) == 100.0f);
}

TEST_CASE("tracker linking: a step too small for the footage is derived from it, or reported with the value that keeps it") {
    // 5 particles 100 px apart moving 25 px/frame for 12 frames: at max-step 20 no track gets a second
    // point, so all 60 detections are lost; the scan (20, 30, 45, …) finds 30 the smallest step that
    // links them (exact by construction: every true step is 25 px, every wrong partner ≥ 100 px away).
    std::vector<std::vector<rasp::Detection>> frames(12);
    for (int k = 0; k < 12; ++k)
        for (int p = 0; p < 5; ++p) {
            rasp::Detection d;
            d.u = 10 + 25.0 * k;
            d.v = 50 + 100.0 * p;
            d.area = 5;
            frames[size_t(k)].push_back(d);
        }
    rasp::LinkOptions o;  // maxStep 20
    const rasp::StepChoice derived = rasp::chooseMaxStep(frames, o, true);
    CHECK(derived.derived);
    CHECK(derived.maxStep == doctest::Approx(30));
    CHECK(derived.tracks.size() == 5);
    CHECK(derived.suggested.unlinked == 0);
    CHECK(derived.atGiven.unlinked == 60);
    const rasp::StepChoice given = rasp::chooseMaxStep(frames, o, false);
    CHECK_FALSE(given.derived);
    CHECK(given.tracks.empty());
    CHECK(given.warning.find("60 of 60 detections were left unlinked at --max-step 20") != std::string::npos);
    CHECK(given.warning.find("--max-step 30 links all but 0") != std::string::npos);
    // A step that links everything already: no warning, nothing derived.
    o.maxStep = 40;
    const rasp::StepChoice enough = rasp::chooseMaxStep(frames, o, true);
    CHECK_FALSE(enough.derived);
    CHECK(enough.warning.empty());
    CHECK(enough.tracks.size() == 5);
}
