#include "render/frames/frame_recorder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "render/camera/camera_parse.h"
#include "render/image/color_map.h"
#include "render/frames/frame_state.h"
#include "render/frames/offscreen_renderer.h"
#include "render/image/overlay.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/binary_blob.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/subprocess.h"
#include "sandbox/geometry/mesh_collider.h"

namespace rasp {

namespace {
namespace fs = std::filesystem;

std::string frameName(long long k) {
    char b[32];
    std::snprintf(b, sizeof b, "frame_%06lld.png", k);
    return b;
}

}  // namespace

FrameRecorder::FrameRecorder(const std::vector<CameraDef>& cameras, const World& w, const std::string& outDir,
                             bool saveStates)
    : outDir_(outDir), dt_(w.dt), saveStates_(saveStates) {
    for (const CameraDef& d : cameras) {
        Camera c;
        c.def = d;
        c.pin = PinholeCamera::fromDef(d);
        c.dir = outDir + "/frames/" + d.name;
        // One context per camera: OSMesa renders into a buffer of the camera's size.
        c.renderer = std::make_shared<OffscreenRenderer>(d.width, d.height);
        schedule(c, w.dt);
        cams_.push_back(std::move(c));
    }
    // Analytic planes are infinite: drawn as a square patch around the particles, as in the VTK output.
    Aabb b;
    for (const Vec3& x : w.x) b.extend(x);
    const double half = b.valid() ? std::max(0.6 * (b.hi - b.lo).maxCoeff(), 10 * w.maxRadius()) : 0.05;
    scene_ = captureFrameScene(w, half);
}

FrameRecorder::~FrameRecorder() = default;

void FrameRecorder::schedule(Camera& c, double dt) const {
    c.subSteps.clear();
    for (double t : subframeTimes(c.def, double(c.nextFrame) / c.def.fps))
        c.subSteps.push_back(std::max(0LL, std::llround(t / dt)));
    c.nextSub = 0;
    c.subImages.clear();
}

void FrameRecorder::start(const World& w) {
    for (Camera& c : cams_) {
        ensureDirectory(outDir_ + "/frames");
        ensureDirectory(c.dir);
        for (const auto& e : fs::directory_iterator(c.dir)) {
            const std::string n = e.path().filename().string();
            if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".png") fs::remove(e.path());
        }
        c.pin.writeCalibrationFile(c.dir + "/calibration.yaml");
    }
    if (saveStates_) {
        ensureDirectory(statesDir());
        for (const auto& e : fs::directory_iterator(statesDir())) {
            const std::string n = e.path().filename().string();
            if (n.rfind("state_", 0) == 0 && e.path().extension() == ".bin") fs::remove(e.path());
        }
        writeFileAtomic(statesDir() + "/tools.bin", encodeFrameScene(scene_));
        std::vector<CameraDef> defs;
        for (const Camera& c : cams_) defs.push_back(c.def);
        writeFileAtomic(statesDir() + "/cameras.yaml",
                        "# The cameras of this run. Edit and pass to `sandbox render OUT --cameras FILE`, or change\n"
                        "# keys with `sandbox render OUT --set cameras.0.position=[x,y,z]` (render/README.md).\n" +
                            cameraListYaml(defs));
    }
    afterStep(w);
}

Image FrameRecorder::renderNow(Camera& c, const World& w) {
    // Cameras that take a frame at the same step share one saved state.
    if (state_.step != w.step || state_.particles() != w.size() || !haveState_) {
        state_ = captureFrameState(w);
        haveState_ = true;
        if (saveStates_) writeFileAtomic(statesDir() + "/" + frameStateFileName(w.step), encodeFrameState(state_));
    }
    return c.renderer->render(c.pin, frameContent(c.def, scene_, state_));
}

void FrameRecorder::afterStep(const World& w) {
    for (Camera& c : cams_) {
        while (c.nextSub < int(c.subSteps.size()) && c.subSteps[size_t(c.nextSub)] <= w.step) {
            const auto t0 = std::chrono::steady_clock::now();
            c.subImages.push_back(renderNow(c, w));
            ++c.nextSub;
            if (c.nextSub == int(c.subSteps.size())) {
                const Image img = c.subImages.size() == 1 ? c.subImages[0] : averageImages(c.subImages);
                writePng(img, c.dir + "/" + frameName(c.nextFrame));
                ++framesWritten_;
                ++c.nextFrame;
                schedule(c, w.dt);
            }
            renderSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
    }
}

bool encodeFrameVideo(const std::string& frameDir, const std::string& mp4, double playbackFps, long long frames,
                      bool quiet) {
    const std::string tmp = mp4.substr(0, mp4.size() - 4) + ".tmp.mp4";
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.9g", playbackFps);
    // yuv420p (what browsers play) needs even sizes: pad by one pixel if needed. One encoder thread
    // keeps the file identical from run to run.
    const std::vector<std::string> cmd = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", rate,
                                          "-i", frameDir + "/frame_%06d.png", "-c:v", "libx264", "-threads", "1",
                                          "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                          "-movflags", "+faststart", "-fflags", "+bitexact", "-flags:v", "+bitexact",
                                          tmp};
    const ExitStatus status = runProgram(cmd);
    if (!status.ok()) {
        std::fprintf(stderr, "warning: no video (%s); the PNG frames in %s are complete. Command: %s\n",
                     describeExit("ffmpeg", status).c_str(), frameDir.c_str(), commandLine(cmd).c_str());
        return false;
    }
    std::error_code ec;
    fs::rename(tmp, mp4, ec);
    if (ec) throw InputError("cannot rename '" + tmp + "' to '" + mp4 + "': " + ec.message());
    if (!quiet) std::fprintf(stderr, "video: %s (%lld frames at %s fps)\n", mp4.c_str(), frames, rate);
    return true;
}

bool FrameRecorder::encodeVideos(bool quiet) const {
    bool ok = true;
    for (const Camera& c : cams_)
        if (c.nextFrame > 0)
            ok = encodeFrameVideo(c.dir, outDir_ + "/frames/" + c.def.name + ".mp4", c.def.playbackFps, c.nextFrame,
                                  quiet) && ok;
    return ok;
}

std::string FrameRecorder::saveState() const {
    BlobWriter b;
    for (const Camera& c : cams_) {
        b.pod(c.nextFrame);
        b.pod(int64_t(c.subImages.size()));
        for (const Image& img : c.subImages) {
            b.pod(int32_t(img.width));
            b.pod(int32_t(img.height));
            b.vec(img.rgb);
        }
    }
    return b.buf;
}

void FrameRecorder::loadState(const std::string& blob) {
    BlobReader r(blob, "restart file: camera state");
    for (Camera& c : cams_) {
        r.pod(c.nextFrame);
        // The schedule of that frame follows from its index; then its finished sub-frames.
        schedule(c, dt_);
        const int64_t n = r.pod<int64_t>();
        std::vector<Image> subs;
        for (int64_t k = 0; k < n; ++k) {
            Image img;
            img.width = r.pod<int32_t>();
            img.height = r.pod<int32_t>();
            r.vec(img.rgb);
            if (img.width < 1 || img.height < 1 || img.rgb.size() != size_t(img.width) * size_t(img.height) * 3) r.fail();
            subs.push_back(std::move(img));
        }
        if (n > int64_t(c.subSteps.size())) throw InputError("restart file: camera state does not match the scene");
        c.nextSub = int(n);
        c.subImages = std::move(subs);
    }
    if (!r.atEnd()) throw InputError("restart file: camera state does not match the scene's cameras");
}

}  // namespace rasp
