// Camera frames written during a run (render/frames/frame_recorder.cpp): the files exist at the camera's frame
// rate, are not blank, are byte-identical on a rerun, the MP4 has that many frames at the playback rate
// (ffprobe, an independent reader), and bad camera input in a scene is a located error.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/subprocess.h"
#include "sandbox/scene/scene.h"
#include "tests/run_helpers.h"
#include "tests/study_materials.h"

namespace {

namespace fs = std::filesystem;
using rasp::test::slurp;

// Three spheres falling onto a plate; a 160 x 120 camera at 1000 fps for 5 ms: frames at t = 0..5 ms.
const std::string kScene = std::string(R"(
name: frames_check
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time: {dt: 1.0e-6, duration: 0.005}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - list:
      material: zirconia
      spheres:
        - {position: [0, 0, 0.002], radius: 5.0e-4, velocity: [0, 0, -0.5]}
        - {position: [0.0015, 0, 0.002], radius: 5.0e-4, velocity: [0, 0, -1.0]}
        - {position: [-0.0015, 0, 0.003], radius: 5.0e-4}
tools:
  - {name: plate, material: al6061, box: {size: [0.01, 0.01, 0.001]}, position: [0, 0, -0.0005]}
cameras:
  - name: side
    position: [0, -0.02, 0.002]
    look_at: [0, 0, 0.001]
    up: [0, 0, 1]
    vertical_fov_deg: 20
    resolution: [160, 120]
    fps: 1000
    playback_fps: 10
output: {plots: false}
)";

std::string writeScene(const std::string& dir, const std::string& text = kScene) {
    rasp::ensureDirectory("build");
    rasp::ensureDirectory("build/test_out");
    rasp::ensureDirectory(dir);
    rasp::writeFileAtomic(dir + "/scene.yaml", text);
    return dir + "/scene.yaml";
}

std::string command(const std::vector<std::string>& argv) {
    rasp::ProcessPipe p(argv, rasp::ProcessPipe::Mode::ReadStdout);
    return p.readAll();
}

}  // namespace

TEST_CASE("camera frames are written at the camera rate, not blank, identical on a rerun, and encoded to MP4") {
    const std::string dir = "build/test_out/frames";
    const std::string scene = writeScene(dir);
    REQUIRE(rasp::test::runQuiet(scene, dir + "/a") == 0);
    REQUIRE(rasp::test::runQuiet(scene, dir + "/b") == 0);
    // t = 0, 1, ..., 5 ms: six frames (the last at the final step).
    int frames = 0;
    for (int k = 0; k < 10; ++k) {
        char name[64];
        std::snprintf(name, sizeof name, "/frames/side/frame_%06d.png", k);
        if (!fs::exists(dir + "/a" + name)) break;
        ++frames;
        const std::string a = slurp(dir + "/a" + name), b = slurp(dir + "/b" + name);
        CHECK(a == b);
        CHECK(a.size() > 1000);  // a blank 160 x 120 PNG compresses to a few hundred bytes
    }
    CHECK(frames == 6);
    CHECK(fs::exists(dir + "/a/frames/side/calibration.yaml"));
    // The video: ffprobe counts the frames it decodes and reads the duration (6 frames at 10 fps = 0.6 s).
    const std::string mp4 = dir + "/a/frames/side.mp4";
    REQUIRE(fs::exists(mp4));
    const std::string n = command({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                   "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0", mp4});
    CHECK(std::stoi(n) == frames);
    const std::string d = command({"ffprobe", "-v", "error", "-show_entries", "format=duration", "-of", "csv=p=0", mp4});
    CHECK(std::stod(d) == doctest::Approx(0.6).epsilon(0.05));
}

TEST_CASE("a camera faster than one frame per step is an error naming the fps key") {
    std::string text = kScene;
    text.replace(text.find("fps: 1000\n"), 10, "fps: 2.0e6\n");
    try {
        rasp::parseSceneString(text, "scenes/x.yaml");
        FAIL("expected an InputError");
    } catch (const rasp::InputError& e) {
        const std::string m = e.what();
        CHECK(m.find("cameras.0.fps") != std::string::npos);
        CHECK(m.find("at most") != std::string::npos);
    }
}
