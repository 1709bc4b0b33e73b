// Rendering benchmark (issue 4): frames per second of the OSMesa renderer for 40 000 spheres and the two
// generated Dual-Rasp cutters at 1280 x 800, seen by the side-view camera of scenes/dual_rasp.yaml.
//
//   build/rasp_bench render [FRAMES]      (bench/render.sh runs it, then a whole run for the time share)
//
// The particles: a bed of 1 mm spheres on a jittered 1 mm lattice, 70 x 48 x 11 (36 960), and 3 040
// cuttings in flight above it (random in the 80 x 20 x 40 mm above the bed) — the content of a Dual-Rasp
// frame at 40 000 spheres. Speeds are random in [0, 6] m/s (colour by speed, with colour bar and time
// stamp). Timed: render() including the read-back of the image (what a run pays per frame), not the PNG
// encoding (reported separately). Peak memory from getrusage.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "render/camera/camera.h"
#include "sandbox/core/build_info.h"
#include "render/image/color_map.h"
#include "render/image/image.h"
#include "render/frames/offscreen_renderer.h"
#include "render/image/overlay.h"
#include "sandbox/geometry/part_library.h"

namespace {

using namespace rasp;

double seconds(std::chrono::steady_clock::time_point a) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

int renderBench(int frames) {
    const int w = 1280, h = 800;
    CameraDef def;
    def.name = "side";
    def.position = {0, -0.30, 0.040};
    def.lookAt = {0, 0, 0.040};
    def.up = {0, 0, 1};
    def.verticalFovDeg = 20;
    def.width = w;
    def.height = h;
    def.fps = 2000;
    def.coloring.speedMax = 6;
    const PinholeCamera cam = PinholeCamera::fromDef(def);

    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> jitter(-5e-5, 5e-5), speed(0.0, 6.0);
    FrameContent fc;
    auto add = [&](const Vec3& x) {
        fc.sphereCenters.push_back(x);
        fc.sphereRadii.push_back(5e-4);
        fc.sphereColors.push_back(particleColor(def.coloring, fc.sphereCenters.size() - 1, speed(rng)));
    };
    for (int i = 0; i < 70; ++i)
        for (int j = 0; j < 48; ++j)
            for (int k = 0; k < 11; ++k)
                add({-0.0345 + 1e-3 * i + jitter(rng), -0.0235 + 1e-3 * j + jitter(rng), 5e-4 + 1e-3 * k + jitter(rng)});
    std::uniform_real_distribution<double> fx(-0.040, 0.040), fy(-0.010, 0.010), fz(0.012, 0.052);
    while (fc.sphereCenters.size() < 40000) add({fx(rng), fy(rng), fz(rng)});

    const GeneratedPart cutter = generatePartFromFile(std::string(sourceDir()) + "/assets/cutter_default.yaml");
    // As in scenes/dual_rasp.yaml: axes along y, centres 24 mm either side of the gap, 28 mm up.
    const Mat3 axisAlongY = Eigen::AngleAxisd(0.5 * 3.14159265358979323846, Vec3::UnitX()).toRotationMatrix();
    fc.meshes.push_back({&cutter.mesh, axisAlongY, Vec3(-0.024, 0, 0.028), Rgb8{170, 175, 185}, false});
    fc.meshes.push_back({&cutter.mesh, axisAlongY, Vec3(0.024, 0, 0.028), Rgb8{170, 175, 185}, false});
    fc.colorBar = ColorBarSpec{0.0, 6.0, "speed [m/s]"};

    OffscreenRenderer renderer(w, h);
    std::printf("renderer: %s\n", renderer.glDescription().c_str());
    std::printf("scene: %zu spheres, 2 cutters x %zu triangles, %d x %d px\n", fc.sphereCenters.size(),
                cutter.mesh.triangles.size(), w, h);
    auto framesPerSecond = [&](int n) {
        fc.overlayLines = {formatTimeStamp(0)};
        renderer.render(cam, fc);  // llvmpipe compiles its shader variants on first use
        const auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < n; ++k) {
            fc.overlayLines = {formatTimeStamp(k * 5e-4)};
            renderer.render(cam, fc);
        }
        return n / seconds(t0);
    };
    const double culled = framesPerSecond(frames);
    const RenderStats stats = renderer.lastStats();
    const Image img = renderer.render(cam, fc);
    const std::string png = "out/bench/render_bench.png";
    std::filesystem::create_directories("out/bench");
    const auto tp = std::chrono::steady_clock::now();
    writePng(img, png);
    const double pngSeconds = seconds(tp);
    renderer.setOcclusionCulling(false);
    const double all = framesPerSecond(std::max(3, frames / 4));
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("render: %.2f frames/s with occlusion culling (%zu of %zu spheres drawn), %.2f frames/s drawing all\n",
                culled, stats.spheresDrawn, stats.spheres, all);
    std::printf("png: %.1f ms per frame (%s)\n", 1e3 * pngSeconds, png.c_str());
    std::printf("peak memory: %.1f MiB\n", double(ru.ru_maxrss) / 1024.0);
    return 0;
}

}  // namespace

int neighborBench(int argc, char** argv);  // bench/neighbor_bench.cpp
int broadphaseBench(int argc, char** argv);  // bench/broadphase_bench.cpp

int main(int argc, char** argv) {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "render") return renderBench(argc > 2 ? std::max(1, std::atoi(argv[2])) : 30);
    if (what == "neighbors") return neighborBench(argc, argv);
    if (what == "broadphase") return broadphaseBench(argc, argv);
    std::fprintf(stderr, "usage: rasp_bench render [FRAMES] | rasp_bench neighbors [BED.csv] [BUILDS] | rasp_bench broadphase ...\n");
    return 2;
}
