#pragma once
// Synthetic footage with known truth for the particle tracker's proof (tests/test_tracker.cpp):
// spheres in ballistic flight (x(t) = x0 + v0 t + ½ g t², exact in vacuum) in front of a side-view
// camera, rendered by our renderer with motion blur (sub-frames over the exposure) and sensor noise
// (render/image/sensor_noise.h), and the comparison of what the tracker finds with the exact states.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "render/camera/camera.h"
#include "render/image/image.h"
#include "render/frames/offscreen_renderer.h"
#include "render/image/sensor_noise.h"
#include "sandbox/track/gray_frame.h"
#include "sandbox/stats/statistics.h"
#include "sandbox/track/track_camera.h"
#include "sandbox/track/track_metrics.h"

namespace rasp::test {

constexpr double kTrackG = -9.81;  ///< gravity along z [m/s²]

struct BallisticParticle {
    Vec3 x0 = Vec3::Zero();  ///< position at t = 0 [m]
    Vec3 v0 = Vec3::Zero();  ///< velocity at t = 0 [m/s]
    double radius = 0;       ///< [m]
    Vec3 x(double t) const { return x0 + v0 * t + 0.5 * Vec3(0, 0, kTrackG) * t * t; }
    Vec3 v(double t) const { return v0 + Vec3(0, 0, kTrackG) * t; }
};

/// Side view: camera on −y looking at the origin along +y, z up; the flow moves in the plane y = 0.
inline CameraDef sideCamera(int width, int height, double fps, double exposure, int subframes) {
    CameraDef d;
    d.name = "side";
    d.position = Vec3(0, -0.25, 0);
    d.lookAt = Vec3(0, 0, 0);
    d.up = Vec3::UnitZ();
    d.verticalFovDeg = 2.0 * std::atan(0.02 / 0.25) * 180.0 / 3.14159265358979323846;  // 40 mm tall at y = 0
    d.width = width;
    d.height = height;
    d.fps = fps;
    d.exposureS = exposure;
    d.subframes = subframes;
    d.coloring.mode = ColorBy::Fixed;
    d.coloring.fixed = Rgb8{220, 220, 220};
    d.background = Rgb8{30, 30, 30};
    d.showColorBar = false;
    d.showTime = false;
    return d;
}

/// Frame k: sub-frames at subframeTimes(def, k / fps) averaged, then noise seeded with seed + k.
inline std::vector<GrayFrame> renderFlow(const CameraDef& def, const std::vector<BallisticParticle>& ps, int frames,
                                         const SensorNoise& noise, uint64_t seed, std::vector<Image>* rgbOut = nullptr) {
    const PinholeCamera cam = PinholeCamera::fromDef(def);
    OffscreenRenderer renderer(def.width, def.height);
    std::vector<GrayFrame> out;
    for (int k = 0; k < frames; ++k) {
        std::vector<Image> subs;
        for (double t : subframeTimes(def, k / def.fps)) {
            FrameContent f;
            f.background = def.background;
            for (const BallisticParticle& p : ps) {
                f.sphereCenters.push_back(p.x(t));
                f.sphereRadii.push_back(p.radius);
                f.sphereColors.push_back(def.coloring.fixed);
            }
            subs.push_back(renderer.render(cam, f));
        }
        Image im = averageImages(subs);
        addSensorNoise(im, noise, seed + uint64_t(k));
        GrayFrame g;
        g.width = im.width;
        g.height = im.height;
        g.pixels.resize(size_t(im.width) * im.height);
        // Grey = mean of the channels (the particles are grey, so this is their value).
        for (size_t q = 0; q < g.pixels.size(); ++q)
            g.pixels[q] = uint8_t((int(im.rgb[3 * q]) + im.rgb[3 * q + 1] + im.rgb[3 * q + 2] + 1) / 3);
        out.push_back(std::move(g));
        if (rgbOut) rgbOut->push_back(std::move(im));
    }
    return out;
}

/// The calibration the tracker reads, from the renderer's own file text.
inline CalibratedCamera calibrationOf(const CameraDef& def) {
    return parseCameraCalibration(PinholeCamera::fromDef(def).calibrationYaml(), "test-calibration.yaml");
}

/// Random flow: n particles, speeds U(s0, s1) [m/s], elevations U(e0, e1) [deg] in the x–z plane, depth
/// y U(−dy, dy) [m], start positions x U(x0, x1), z U(z0, z1) [m]. Seeded (xoshiro256**).
struct FlowSpec {
    int n = 20;
    double radius = 0.6e-3;
    double speedLo = 2, speedHi = 4;
    double elevLo = -20, elevHi = 50;
    double depth = 0;
    double xLo = -0.04, xHi = 0.0, zLo = -0.017, zHi = 0.017;
};
inline std::vector<BallisticParticle> randomFlow(const FlowSpec& s, uint64_t seed) {
    Xoshiro256StarStar rng(seed);
    auto u = [&](double lo, double hi) { return lo + (hi - lo) * (double(rng.next() >> 11) / 9007199254740992.0); };
    std::vector<BallisticParticle> ps;
    for (int i = 0; i < s.n; ++i) {
        BallisticParticle p;
        p.radius = s.radius;
        p.x0 = Vec3(u(s.xLo, s.xHi), u(-s.depth, s.depth), u(s.zLo, s.zHi));
        const double sp = u(s.speedLo, s.speedHi), e = u(s.elevLo, s.elevHi) * 3.14159265358979323846 / 180.0;
        p.v0 = Vec3(sp * std::cos(e), 0, sp * std::sin(e));
        ps.push_back(p);
    }
    return ps;
}

/// Accuracy of detections and tracks against the truth.
struct Accuracy {
    long long truthVisible = 0;      ///< particle images fully inside the frame
    long long truthResolvable = 0;   ///< … and no other particle centre within `resolve` px
    long long detections = 0;
    long long matchedTruth = 0, matchedResolvable = 0, matchedDetections = 0;
    double recall() const { return double(matchedTruth) / double(truthVisible); }
    double recallResolvable() const { return double(matchedResolvable) / double(truthResolvable); }
    double precision() const { return double(matchedDetections) / double(detections); }
    std::vector<double> errPx, errMm;  ///< per matched detection
};

/// Truth image positions of frame k, at the middle of the exposure (where the blurred centroid is).
struct TruthPoint {
    int id;
    double u, v;
    double radiusPx;
};
inline std::vector<TruthPoint> truthAt(const CameraDef& def, const std::vector<BallisticParticle>& ps, int k) {
    const PinholeCamera cam = PinholeCamera::fromDef(def);
    const double t = k / def.fps + 0.5 * def.exposureS;
    std::vector<TruthPoint> out;
    for (size_t i = 0; i < ps.size(); ++i) {
        const PixelProjection p = cam.project(ps[i].x(t));
        const double rpx = cam.fx * ps[i].radius / p.depth;
        if (p.u - rpx < 0 || p.v - rpx < 0 || p.u + rpx > def.width - 1 || p.v + rpx > def.height - 1) continue;
        out.push_back({int(i), p.u, p.v, rpx});
    }
    return out;
}

/// Greedy one-to-one matching of truth and detections within `radius` px (nearest pairs first).
/// Returns for each detection the truth id or −1.
inline std::vector<int> matchFrame(const std::vector<TruthPoint>& truth, const std::vector<Detection>& det, double radius) {
    std::vector<std::tuple<double, size_t, size_t>> pairs;
    for (size_t a = 0; a < truth.size(); ++a)
        for (size_t b = 0; b < det.size(); ++b) {
            const double d = std::hypot(truth[a].u - det[b].u, truth[a].v - det[b].v);
            if (d <= radius) pairs.emplace_back(d, a, b);
        }
    std::sort(pairs.begin(), pairs.end());
    std::vector<char> usedT(truth.size(), 0);
    std::vector<int> out(det.size(), -1);
    for (const auto& [d, a, b] : pairs) {
        if (usedT[a] || out[b] >= 0) continue;
        usedT[a] = 1;
        out[b] = truth[a].id;
    }
    return out;
}

}  // namespace rasp::test
