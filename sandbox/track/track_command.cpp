#include "sandbox/track/track_command.h"
#include "sandbox/core/json.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>

#include "render/image/color_map.h"
#include "render/image/image.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/subprocess.h"
#include "sandbox/track/track_frames.h"
#include "sandbox/track/track_metrics.h"

namespace rasp {

namespace fs = std::filesystem;

namespace {

/// Bresenham line, clipped to the image.
void drawLine(Image& im, double u0, double v0, double u1, double v1, Rgb8 c) {
    int x0 = int(std::lround(u0)), y0 = int(std::lround(v0));
    const int x1 = int(std::lround(u1)), y1 = int(std::lround(v1));
    const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
    const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (int guard = 0; guard < 100000; ++guard) {
        if (im.contains(x0, y0)) im.set(x0, y0, c);
        if (x0 == x1 && y0 == y1) break;
        const int e2 = 2 * err;
        if (e2 >= dy) { err += dy; x0 += sx; }
        if (e2 <= dx) { err += dx; y0 += sy; }
    }
}

void drawCircle(Image& im, double u, double v, double r, Rgb8 c) {
    const int n = 24;
    for (int k = 0; k < n; ++k) {
        const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
        drawLine(im, u + r * std::cos(a0), v + r * std::sin(a0), u + r * std::cos(a1), v + r * std::sin(a1), c);
    }
}

/// Re-reads the frames and pipes them, with the tracks drawn, to ffmpeg (H.264) → OUT/overlay.mp4.
bool writeOverlay(FrameSource& src, const std::vector<ImageTrack>& tracks, const TrackOptions& o) {
    const std::string mp4 = o.outDir + "/overlay.mp4", tmp = o.outDir + "/overlay.tmp.mp4";
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.9g", o.overlayFps);
    const std::vector<std::string> cmd = {
        "ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgb24", "-s",
        std::to_string(src.width()) + "x" + std::to_string(src.height()), "-framerate", rate, "-i", "-", "-c:v",
        "libx264", "-threads", "1", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags",
        "+faststart", "-fflags", "+bitexact", "-flags:v", "+bitexact", tmp};
    // If ffmpeg dies, writing to its pipe fails with EPIPE (ProcessPipe::write never lets SIGPIPE end us).
    std::unique_ptr<ProcessPipe> p;
    try {
        p = std::make_unique<ProcessPipe>(cmd, ProcessPipe::Mode::WriteStdin);
    } catch (const SubprocessError& e) {
        std::fprintf(stderr, "[track] warning: no overlay video (%s). Command: %s\n", e.what(), commandLine(cmd).c_str());
        return false;
    }
    const int tail = 20;  // frames of history drawn behind each particle
    src.rewind();
    GrayFrame f;
    bool ok = true;
    while (ok && src.next(f)) {
        const int k = src.index() - 1;
        Image im(f.width, f.height);
        for (size_t q = 0; q < f.pixels.size(); ++q) im.rgb[3 * q] = im.rgb[3 * q + 1] = im.rgb[3 * q + 2] = f.pixels[q];
        for (const ImageTrack& t : tracks) {
            if (t.points.front().frame > k || t.points.back().frame < k - tail) continue;
            const Rgb8 c = idColor(uint64_t(t.id));
            const TrackPoint* prev = nullptr;
            for (const TrackPoint& pt : t.points) {
                if (pt.frame > k) break;
                if (pt.frame < k - tail) continue;
                if (prev) drawLine(im, prev->u, prev->v, pt.u, pt.v, c);
                prev = &pt;
                if (pt.frame == k) drawCircle(im, pt.u, pt.v, 5.0, c);
            }
        }
        ok = p->write(im.rgb.data(), im.rgb.size());
    }
    const ExitStatus status = p->close();
    ok = status.ok() && ok;
    if (!ok) {
        std::error_code ec;
        fs::remove(tmp, ec);
        std::fprintf(stderr, "[track] warning: ffmpeg failed writing the overlay video (%s). Command: %s\n",
                     describeExit("ffmpeg", status).c_str(), commandLine(cmd).c_str());
        return false;
    }
    std::error_code ec;
    fs::rename(tmp, mp4, ec);
    if (ec) throw InputError("cannot rename '" + tmp + "' to '" + mp4 + "': " + ec.message());
    return true;
}

/// metrics.json's description of the run: input, detection and linking settings, what was found.
Json trackerJson(const TrackOptions& o, const FrameSource& src, const TrackResult& r, const StepChoice& step,
                 double sigmaSum, double thresholdSum) {
    Json extra = Json::object();
    extra["input"] = o.input;
    extra["calibration"] = o.calibration;
    extra["frames"] = int64_t(r.frames);
    extra["fps"] = o.fps;
    extra["exposure_s"] = o.exposureS;
    extra["image_size"] = Json::array({src.width(), src.height()});
    extra["detections"] = int64_t(r.detections);
    extra["noise_sigma_mean"] = r.frames ? Json(sigmaSum / r.frames) : Json(nullptr);
    extra["threshold_mean"] = r.frames ? Json(thresholdSum / r.frames) : Json(nullptr);
    extra["tracks"] = int64_t(r.tracks);
    extra["unlinked_detections"] = int64_t(r.unlinked);
    if (o.haveSurface) {
        Json sj = Json::object();
        sj["point"] = Json::array({o.surface.point.x(), o.surface.point.y(), o.surface.point.z()});
        sj["normal"] = Json::array({o.surface.normal.x(), o.surface.normal.y(), o.surface.normal.z()});
        if (o.haveBounds) {
            const Vec3 &lo = o.surfaceBounds.lo, &hi = o.surfaceBounds.hi;
            sj["bounds"]["min"] = Json::array({lo.x(), lo.y(), lo.z()});
            sj["bounds"]["max"] = Json::array({hi.x(), hi.y(), hi.z()});
        }
        extra["surface"] = sj;
    }
    Json det = Json::object();
    det["threshold"] = o.detect.threshold > 0 ? Json(o.detect.threshold) : Json("auto");
    det["sigma_factor"] = o.detect.sigmaFactor;
    det["min_area_px"] = int64_t(o.detect.minArea);
    det["separation_px"] = o.detect.separation;
    det["polarity"] = o.detect.polarity == DetectOptions::Polarity::Bright ? "bright"
                      : o.detect.polarity == DetectOptions::Polarity::Dark ? "dark"
                                                                           : "both";
    det["roi"] = Json::array({o.detect.roi[0], o.detect.roi[1], std::min(o.detect.roi[2], src.width()),
                              std::min(o.detect.roi[3], src.height())});
    extra["detect"] = det;
    Json link = Json::object();
    link["gate_px"] = o.link.gate;
    link["max_step_px"] = step.maxStep;
    link["max_step_source"] = step.derived ? "derived from the footage (sandbox/track/track_step.h)"
                              : o.deriveMaxStep ? "default (no larger step links more of the footage)"
                                                : "--max-step";
    Json scan = Json::array();
    for (const StepTrial& t : step.scan) {
        Json e = Json::object();
        e["max_step_px"] = t.maxStep;
        e["tracks"] = int64_t(t.tracks);
        e["unlinked_detections"] = int64_t(t.unlinked);
        scan.push_back(e);
    }
    link["max_step_scan"] = scan;
    if (!step.warning.empty()) link["warning"] = step.warning;
    link["max_gap"] = int64_t(o.link.maxGap);
    link["min_length"] = int64_t(o.link.minLength);
    link["bridge_gap"] = int64_t(o.link.bridgeGap);
    link["bridge_growth_px_per_frame"] = o.link.bridgeGrowth;
    extra["link"] = link;
    return extra;
}

}  // namespace

TrackResult runTracker(const TrackOptions& o) {
    const CalibratedCamera cam = readCameraCalibration(o.calibration);
    const FlowFrame frame = makeFlowFrame(o.forward, o.up);
    FrameSource src(o.input);
    if (src.width() != cam.width || src.height() != cam.height)
        throw InputError("track: the frames of '" + o.input + "' are " + std::to_string(src.width()) + " x " +
                         std::to_string(src.height()) + " px, the calibration '" + o.calibration + "' is for " +
                         std::to_string(cam.width) + " x " + std::to_string(cam.height) + " px");
    if (o.detect.roi[0] >= src.width() || o.detect.roi[1] >= src.height())
        throw InputError("track: --roi starts outside the " + std::to_string(src.width()) + " x " +
                         std::to_string(src.height()) + " px frames");
    ensureDirectory(o.outDir);

    // Pass 1: the static background.
    BackgroundModel bg(o.backgroundFrames);
    GrayFrame f;
    while (src.next(f)) bg.offer(f);
    const std::vector<float> background = bg.median();

    // Pass 2: detect; then link (the detections are kept: the step scan links them several times).
    src.rewind();
    TrackResult r;
    std::vector<std::vector<Detection>> perFrame;
    std::string detCsv = "frame,u,v,area,mass\n";
    char line[160];
    double seconds = 0, sigmaSum = 0, thresholdSum = 0;
    while (src.next(f)) {
        const auto t0 = std::chrono::steady_clock::now();
        const FrameDetections d = detectParticles(f, background, o.detect);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const Detection& p : d.particles) {
            std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%d,%.6g\n", r.frames, p.u, p.v, p.area, p.mass);
            detCsv += line;
        }
        r.detections += static_cast<long long>(d.particles.size());
        sigmaSum += d.sigma;
        thresholdSum += d.threshold;
        perFrame.push_back(d.particles);
        ++r.frames;
    }
    const auto tLink = std::chrono::steady_clock::now();
    StepChoice step = chooseMaxStep(perFrame, o.link, o.deriveMaxStep);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - tLink).count();
    const std::vector<ImageTrack> tracks = std::move(step.tracks);
    r.detectLinkSeconds = seconds;
    r.maxStep = step.maxStep;
    r.maxStepDerived = step.derived;
    r.unlinked = step.derived ? step.suggested.unlinked : step.atGiven.unlinked;
    r.warning = step.warning;
    const std::vector<WorldTrack> world =
        toWorld(tracks, cam, o.plane, FrameTiming{o.fps, 0.5 * o.exposureS}, o.fitFrames);
    r.tracks = world.size();
    const std::vector<WorldTrack> counted =
        o.haveSurface ? atSurfaceCrossing(world, o.surface, o.haveBounds ? &o.surfaceBounds : nullptr, o.fitFrames)
                      : world;
    const Json extra = trackerJson(o, src, r, step, sigmaSum, thresholdSum);

    writeFileAtomic(o.outDir + "/detections.csv", detCsv);
    writeFileAtomic(o.outDir + "/tracks.csv", tracksCsv(world));
    writeFileAtomic(o.outDir + "/metrics.json",
                    dumpJson(trackMetricsJson(counted, frame, o.plane, "footage:" + o.input, o.fitFrames, o.bins, extra)) + "\n");
    writeFileAtomic(o.outDir + "/metrics.csv", trackMetricsCsv(counted, frame, o.plane));
    if (o.overlay) writeOverlay(src, tracks, o);
    // The loss is reported even with --quiet: it changes what the tracks mean.
    if (!r.warning.empty()) std::fprintf(stderr, "[track] %s\n", r.warning.c_str());
    if (!o.quiet)
        std::fprintf(stderr,
                     "[track] %d frames, %lld detections, %zu tracks (--max-step %.4g%s, %lld detections unlinked); "
                     "detection + linking %.3f s (%.1f frames/s) -> %s\n",
                     r.frames, r.detections, r.tracks, r.maxStep, r.maxStepDerived ? ", derived" : "", r.unlinked,
                     seconds, seconds > 0 ? r.frames / seconds : 0.0, o.outDir.c_str());
    return r;
}

int trackCommand(const TrackOptions& o) {
    runTracker(o);
    return 0;
}

}  // namespace rasp
