#include "render/frames/render_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "render/camera/camera_parse.h"
#include "render/frames/frame_recorder.h"
#include "render/frames/frame_state.h"
#include "render/frames/offscreen_renderer.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/time_format.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

namespace {
namespace fs = std::filesystem;

/// step → file, for every saved state of the run.
std::map<long long, std::string> indexStates(const std::string& dir) {
    std::map<long long, std::string> states;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("state_", 0) != 0 || e.path().extension() != ".bin") continue;
        const std::string digits = n.substr(6, n.size() - 10);
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        states[std::stoll(digits)] = e.path().string();
    }
    return states;
}

std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

/// The frame rates whose frame times fall on saved states: the saved-state spacing (in steps) must
/// divide the new frame spacing. For the message when a camera asks for states that were not saved.
std::string suggestRates(const std::map<long long, std::string>& states, double dt) {
    if (states.size() < 2) return "the run saved a single state";
    const long long step = std::next(states.begin())->first - states.begin()->first;
    const double runFps = 1.0 / (double(step) * dt);
    return "the run saved states every " + std::to_string(step) + " steps (" + number(runFps) +
           " frames/s): use that fps or " + number(runFps) + "/n (e.g. " + number(runFps / 2) + ", " +
           number(runFps / 4) + "), with exposure_s: 0 or the run camera's exposure and subframes";
}

void clearFrames(const std::string& dir) {
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".png") fs::remove(e.path());
    }
}
}  // namespace

int renderCommand(const RenderOptions& opt) {
    const std::string statesDir = opt.runDir + "/frames/states";
    const std::string toolsFile = statesDir + "/tools.bin";
    if (!fs::is_regular_file(toolsFile))
        throw InputError("'" + opt.runDir + "' has no saved frame states (" + toolsFile +
                         " is missing): only runs of scenes with `cameras:` and output.frame_states "
                         "left true (the default) save them; run the scene again with a camera");
    const FrameScene scene = decodeFrameScene(readWholeFile(toolsFile), toolsFile);
    const std::map<long long, std::string> states = indexStates(statesDir);
    if (states.empty()) throw InputError("'" + statesDir + "' holds no state_*.bin files: the run saved no frame");

    const std::string camFile = opt.camerasFile.empty() ? statesDir + "/cameras.yaml" : opt.camerasFile;
    YamlDocument doc = YamlDocument::fromFile(camFile);
    doc.applyOverrides(opt.overrides);
    const YamlNode root = doc.root();
    root.expectMap({"cameras"});
    std::vector<std::string> toolNames;
    for (const auto& t : scene.tools) toolNames.push_back(t.name);
    std::vector<CameraDef> cams = parseCameraList(root.at("cameras", "list of camera blocks"), scene.dt, toolNames);
    if (!opt.only.empty()) {
        std::vector<CameraDef> chosen;
        std::vector<std::string> names;
        for (const CameraDef& c : cams) names.push_back(c.name);
        for (const std::string& n : opt.only) {
            auto it = std::find(names.begin(), names.end(), n);
            if (it == names.end())
                throw InputError("--camera '" + n + "': " + camFile + " has the cameras " + quotedList(names));
            chosen.push_back(cams[size_t(it - names.begin())]);
        }
        cams = chosen;
    }

    const std::string out = opt.outDir.empty() ? opt.runDir + "/render" : opt.outDir;
    const long long lastStep = states.rbegin()->first;
    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    long long framesTotal = 0;
    for (const CameraDef& def : cams) {
        const PinholeCamera pin = PinholeCamera::fromDef(def);
        // Which frames: every k whose sub-frames all lie within the saved time span; each must have its states.
        std::vector<std::vector<long long>> frameSteps;
        for (long long k = 0;; ++k) {
            std::vector<long long> steps;
            for (double t : subframeTimes(def, double(k) / def.fps))
                steps.push_back(std::max(0LL, std::llround(t / scene.dt)));
            if (steps.back() > lastStep) break;
            for (long long s : steps)
                if (!states.count(s))
                    throw InputError(camFile + " (cameras." + def.name + "): frame " + std::to_string(k) + " at t = " +
                                     number(double(s) * scene.dt) + " s needs the state at step " + std::to_string(s) +
                                     ", which the run did not save; " + suggestRates(states, scene.dt));
            frameSteps.push_back(std::move(steps));
        }
        const std::string dir = out + "/" + def.name;
        ensureDirectory(dir);
        clearFrames(dir);
        pin.writeCalibrationFile(dir + "/calibration.yaml");
        OffscreenRenderer renderer(def.width, def.height);
        const auto tc = std::chrono::steady_clock::now();
        for (size_t k = 0; k < frameSteps.size(); ++k) {
            std::vector<Image> subs;
            for (long long s : frameSteps[k]) {
                const std::string& file = states.at(s);
                const FrameState st = decodeFrameState(readWholeFile(file), file);
                if (st.step != s) throw InputError("'" + file + "' holds step " + std::to_string(st.step) + ", not " + std::to_string(s));
                subs.push_back(renderer.render(pin, frameContent(def, scene, st)));
            }
            char name[32];
            std::snprintf(name, sizeof name, "/frame_%06zu.png", k);
            writePng(subs.size() == 1 ? subs[0] : averageImages(subs), dir + name);
            ++framesTotal;
            const auto now = std::chrono::steady_clock::now();
            if (!opt.quiet && std::chrono::duration<double>(now - last).count() >= 2.0) {
                last = now;
                const double el = std::chrono::duration<double>(now - tc).count();
                const double eta = el / double(k + 1) * double(frameSteps.size() - k - 1);
                std::fprintf(stderr, "[render] %s: frame %zu/%zu  %.1f frames/s  ETA %s (this camera)\n",
                             def.name.c_str(), k + 1, frameSteps.size(), double(k + 1) / el, hms(eta).c_str());
            }
        }
        if (opt.video && !frameSteps.empty())
            encodeFrameVideo(dir, out + "/" + def.name + ".mp4", def.playbackFps, (long long)frameSteps.size(), opt.quiet);
        if (!opt.quiet)
            std::fprintf(stderr, "[render] %s: %zu frames %dx%d in %s\n", def.name.c_str(), frameSteps.size(), def.width,
                         def.height, dir.c_str());
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!opt.quiet)
        std::fprintf(stderr, "[render] %lld frames in %.1f s (%.1f frames/s)\n", framesTotal, el,
                     el > 0 ? double(framesTotal) / el : 0.0);
    return 0;
}

}  // namespace rasp
