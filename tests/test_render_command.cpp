// `sandbox render RUN_DIR` (render/frames/render_command.cpp): frames rendered again after a run from the states
// it saved. With the run's cameras the frames are the run's, byte for byte; with a moved camera a sphere
// appears where the pinhole model of the NEW camera puts the sphere's analytic position (an independent
// check: the position is x0 + v·t of a sphere in free flight, the pixel decoded by ffmpeg from the PNG);
// cameras that need states the run did not save, runs without states and bad keys are clear errors.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/camera/camera.h"
#include "render/frames/frame_state.h"
#include "render/frames/render_command.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/subprocess.h"
#include "tests/run_helpers.h"
#include "tests/study_materials.h"

namespace {

namespace fs = std::filesystem;
using rasp::test::slurp;

// One sphere in free flight (no gravity, nothing to hit) at v = (0.2, 0, 0.1) m/s from (−1, 0, 2) mm,
// seen by a 200 x 150 camera at 1000 fps for 10 ms, in a fixed white on black.
const std::string kScene = std::string(R"(
name: render_again
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, 0]
time: {dt: 1.0e-6, duration: 0.01}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - list:
      material: zirconia
      spheres:
        - {position: [-0.001, 0, 0.002], radius: 5.0e-4, velocity: [0.2, 0, 0.1]}
tools:
  - {name: plate, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, -0.01]}
cameras:
  - name: side
    position: [0, -0.03, 0.002]
    look_at: [0, 0, 0.002]
    up: [0, 0, 1]
    vertical_fov_deg: 20
    resolution: [200, 150]
    fps: 1000
    color_by: fixed
    color: [1, 1, 1]
    background: [0, 0, 0]
    colorbar: false
    timestamp: false
    hide_tools: [plate]
    playback_fps: 10
output: {plots: false}
)";

const rasp::Vec3 kX0(-0.001, 0, 0.002), kV(0.2, 0, 0.1);

std::string prepareRun(const std::string& dir) {
    rasp::ensureDirectory("build/test_out");
    rasp::ensureDirectory(dir);
    rasp::writeFileAtomic(dir + "/scene.yaml", kScene);
    REQUIRE(rasp::test::runQuiet(dir + "/scene.yaml", dir + "/run") == 0);
    return dir + "/run";
}

/// RGB pixels of a PNG, decoded by ffmpeg (an independent PNG reader).
std::vector<unsigned char> decodePng(const std::string& png, int w, int h) {
    std::vector<unsigned char> px(size_t(w) * size_t(h) * 3);
    rasp::ProcessPipe p({"ffmpeg", "-nostdin", "-v", "error", "-i", png, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"},
                        rasp::ProcessPipe::Mode::ReadStdout);
    const size_t got = p.read(px.data(), px.size());
    p.close();
    REQUIRE(got == px.size());
    return px;
}

rasp::RenderOptions options(const std::string& run, const std::string& out) {
    rasp::RenderOptions o;
    o.runDir = run;
    o.outDir = out;
    o.quiet = true;
    return o;
}

std::string errorOf(const rasp::RenderOptions& o) {
    try {
        rasp::renderCommand(o);
    } catch (const rasp::InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("render with the run's cameras reproduces the run's frames byte for byte, and its video") {
    const std::string run = prepareRun("build/test_out/render_cmd_same");
    // Frames at t = 0, 1, ..., 10 ms: eleven states saved, one per frame.
    int states = 0;
    for (const auto& e : fs::directory_iterator(run + "/frames/states"))
        states += e.path().filename().string().rfind("state_", 0) == 0;
    CHECK(states == 11);
    const std::string out = "build/test_out/render_cmd_same/again";
    REQUIRE(rasp::renderCommand(options(run, out)) == 0);
    for (int k = 0; k <= 10; ++k) {
        char name[40];
        std::snprintf(name, sizeof name, "/side/frame_%06d.png", k);
        CHECK_MESSAGE(slurp(run + "/frames" + name) == slurp(out + name), "frame " << k);
    }
    CHECK_FALSE(fs::exists(out + "/side/frame_000011.png"));
    CHECK(slurp(run + "/frames/side/calibration.yaml") == slurp(out + "/side/calibration.yaml"));
    CHECK(fs::file_size(out + "/side.mp4") > 0);
}

TEST_CASE("render with a moved camera puts the sphere where the new pinhole model projects it") {
    const std::string run = prepareRun("build/test_out/render_cmd_moved");
    const std::string out = "build/test_out/render_cmd_moved/top";
    rasp::RenderOptions o = options(run, out);
    // From above and to the side, 320 x 240, every second frame (500 fps on the run's 1000 fps states).
    o.overrides = {"cameras.0.name=oblique", "cameras.0.position=[0.012, -0.02, 0.02]", "cameras.0.up=[0, 1, 0]",
                   "cameras.0.resolution=[320, 240]", "cameras.0.fps=500"};
    o.video = false;
    REQUIRE(rasp::renderCommand(o) == 0);
    rasp::CameraDef def;
    def.position = {0.012, -0.02, 0.02};
    def.lookAt = {0, 0, 0.002};
    def.up = {0, 1, 0};
    def.verticalFovDeg = 20;
    def.width = 320;
    def.height = 240;
    def.fps = 500;
    const rasp::PinholeCamera pin = rasp::PinholeCamera::fromDef(def);
    int frames = 0;
    for (int k = 0; k <= 5; ++k, ++frames) {
        char name[40];
        std::snprintf(name, sizeof name, "/oblique/frame_%06d.png", k);
        REQUIRE(fs::exists(out + name));
        const std::vector<unsigned char> px = decodePng(out + name, 320, 240);
        double su = 0, sv = 0, n = 0;
        for (int j = 0; j < 240; ++j)
            for (int i = 0; i < 320; ++i)
                if (px[3 * (size_t(j) * 320 + size_t(i))] > 0) su += i, sv += j, n += 1;
        REQUIRE(n > 20);
        const double t = 0.002 * k;
        const rasp::PixelProjection p = pin.project(kX0 + kV * t);
        // Tolerance 0.5 px: the centroid of a sphere's image is its projected centre up to the perspective
        // offset (r/d)² · (off-axis distance) ≈ 0.03 px here, plus pixel quantisation of the edge.
        CHECK_MESSAGE(std::abs(su / n - p.u) < 0.5, "frame " << k << ": u " << su / n << " vs " << p.u);
        CHECK_MESSAGE(std::abs(sv / n - p.v) < 0.5, "frame " << k << ": v " << sv / n << " vs " << p.v);
    }
    CHECK(frames == 6);
    CHECK_FALSE(fs::exists(out + "/oblique/frame_000006.png"));
    const std::string cal = slurp(out + "/oblique/calibration.yaml");
    CHECK(cal.find("image_width: 320") != std::string::npos);
}

TEST_CASE("render errors: states the run did not save, a run without states, an unknown camera key") {
    const std::string run = prepareRun("build/test_out/render_cmd_errors");
    rasp::RenderOptions o = options(run, "build/test_out/render_cmd_errors/x");
    o.overrides = {"cameras.0.fps=300"};
    std::string m = errorOf(o);
    CHECK(m.find("did not save") != std::string::npos);
    CHECK(m.find("every 1000 steps (1000 frames/s)") != std::string::npos);
    o.overrides = {"cameras.0.fov=30"};
    m = errorOf(o);
    CHECK(m.find("unknown key 'fov'") != std::string::npos);
    CHECK(m.find("cameras.0") != std::string::npos);
    o.overrides = {};
    o.only = {"front"};
    m = errorOf(o);
    CHECK(m.find("'side'") != std::string::npos);
    o.only = {};
    o.runDir = "build/test_out/render_cmd_errors";  // the folder holds the scene, not a run
    m = errorOf(o);
    CHECK(m.find("no saved frame states") != std::string::npos);
}

TEST_CASE("a truncated frame-state file is an error naming it") {
    rasp::FrameState s;
    s.time = 0.25;
    s.step = 7;
    s.x = {1, 2, 3};
    s.radius = {0.5f};
    s.speed = {2};
    const std::string bytes = rasp::encodeFrameState(s);
    const rasp::FrameState back = rasp::decodeFrameState(bytes, "a.bin");
    CHECK(back.step == 7);
    CHECK(back.x == s.x);
    CHECK_THROWS_WITH_AS(rasp::decodeFrameState(bytes.substr(0, bytes.size() - 3), "cut.bin"),
                         doctest::Contains("'cut.bin' is truncated or corrupt"), rasp::InputError);
    CHECK_THROWS_WITH_AS(rasp::decodeFrameState("not a state", "x.bin"),
                         doctest::Contains("not a rasp-dem frame-state file"), rasp::InputError);
}

TEST_CASE("a resumed run with a blurred camera saves the same frames and states as an uninterrupted run") {
    const std::string dir = "build/test_out/render_cmd_resume";
    rasp::ensureDirectory("build/test_out");
    rasp::ensureDirectory(dir);
    rasp::writeFileAtomic(dir + "/scene.yaml", kScene);
    // Motion blur (two sub-frames over 0.4 ms) and a cut at 4.2 ms, between the two sub-frames of frame 4.
    const std::vector<std::string> blur = {"cameras.0.exposure_s=4.0e-4", "cameras.0.subframes=2"};
    std::vector<std::string> cut = blur;
    cut.push_back("time.duration=0.0042");
    REQUIRE(rasp::test::runQuiet(dir + "/scene.yaml", dir + "/full", blur) == 0);
    REQUIRE(rasp::test::runQuiet(dir + "/scene.yaml", dir + "/cut", cut) == 0);
    REQUIRE(rasp::test::runQuiet(dir + "/scene.yaml", dir + "/cut", blur, true) == 0);
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir + "/full/frames/states")) files.push_back(e.path().filename().string());
    CHECK(files.size() == 2 + 2 * 10);  // tools.bin, cameras.yaml, two sub-frame states for frames 0..9
    for (const std::string& f : files)
        CHECK_MESSAGE(slurp(dir + "/full/frames/states/" + f) == slurp(dir + "/cut/frames/states/" + f), f);
    for (int k = 0; k < 10; ++k) {
        char name[40];
        std::snprintf(name, sizeof name, "/frames/side/frame_%06d.png", k);
        CHECK_MESSAGE(slurp(dir + "/full" + name) == slurp(dir + "/cut" + name), "frame " << k);
    }
    rasp::RenderOptions o = options(dir + "/cut", dir + "/again");
    o.video = false;
    REQUIRE(rasp::renderCommand(o) == 0);
    CHECK(slurp(dir + "/full/frames/side/frame_000004.png") == slurp(dir + "/again/side/frame_000004.png"));
}
