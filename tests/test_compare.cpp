// `sandbox compare` (sandbox/compare/compare_command.cpp) on results folders: a run's output folder and footage
// metrics in the same schema (as `sandbox track` writes them: no masses, no fates, an unobservable
// angle) are compared on what both observed. The expected deltas are computed here from the CSV rows
// themselves (mean of the footage speeds minus mean of the run's), independently of the statistics code.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/core/atomic_file.h"
#include "sandbox/compare/compare_command.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "tests/run_helpers.h"
#include "tests/study_materials.h"

namespace {

namespace fs = std::filesystem;
using rasp::test::slurp;

// Four projectiles cross the plane z = 10 mm (tests/test_flow_metrics.cpp has the same kind of scene).
const std::string kScene = std::string(R"(
name: compare_check
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time: {dt: 1.0e-5, duration: 0.02, max_rayleigh_fraction: 0.5, min_steps_per_contact: 1}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - list:
      material: zirconia
      spheres:
        - {position: [0, 0, 0], radius: 5.0e-4, velocity: [0, 0, 2]}
        - {position: [0.02, 0, 0], radius: 5.0e-4, velocity: [1, 0, 1]}
        - {position: [-0.02, 0, 0], radius: 5.0e-4, velocity: [-1, 0, 1.5]}
        - {position: [0, 0.02, 0], radius: 5.0e-4, velocity: [0, 1, 1.2]}
metrics:
  window: {start: 0.0, stop: 0.02}
  surface: {point: [0, 0, 0.01], normal: [0, 0, 1]}
  frame: {forward: [1, 0, 0], up: [0, 0, 1]}
  cup: {region: {min: [-0.01, 0.035, 0.015], max: [0.01, 0.045, 0.025]}}
  ground_height: 0.0
output: {plots: false}
)";

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    return cells;
}

}  // namespace

TEST_CASE("compare takes results folders: footage without masses, fates or an angle is compared on what it observed") {
    const std::string dir = "build/test_out/compare_folders";
    rasp::ensureDirectory("build/test_out");
    rasp::ensureDirectory(dir);
    rasp::writeFileAtomic(dir + "/scene.yaml", kScene);
    REQUIRE(rasp::test::runQuiet(dir + "/scene.yaml", dir + "/sim") == 0);

    // "Footage": the same cuttings 10 % faster, elevation unobservable (nan), no mass, fate unknown.
    std::stringstream in(slurp(dir + "/sim/metrics.csv"));
    std::string line, csv;
    std::getline(in, line);
    const std::vector<std::string> header = split(line);
    csv = line + "\n";
    auto col = [&](const std::string& n) { return size_t(std::find(header.begin(), header.end(), n) - header.begin()); };
    double simSum = 0, footSum = 0;
    int n = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> c = split(line);
        const double v = std::stod(c[col("speed")]);
        simSum += v;
        footSum += 1.1 * v;
        ++n;
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", 1.1 * v);
        c[col("speed")] = b;
        c[col("elevation_deg")] = "nan";
        c[col("mass")] = "nan";
        c[col("fate")] = "unknown";
        for (size_t k = 0; k < c.size(); ++k) csv += (k ? "," : "") + c[k];
        csv += "\n";
    }
    REQUIRE(n == 4);
    rasp::ensureDirectory(dir + "/footage");
    rasp::writeFileAtomic(dir + "/footage/metrics.csv", csv);
    rasp::writeFileAtomic(dir + "/footage/metrics.json",
                          R"({"source": "tracker", "cuttings": {"count": 4, "mass": null},
                              "metrics": {"elevation": {"unit": "deg", "observable": false}}})");

    rasp::CompareOptions o;
    o.scenes = {dir + "/sim", dir + "/footage"};
    o.outDir = dir + "/cmp";
    o.resamples = 200;
    o.quiet = true;
    REQUIRE(rasp::compareCommand(o) == 0);
    const rasp::Json j = rasp::readJsonFile(dir + "/cmp/compare.json");
    const rasp::Json& foot = j["designs"][1];
    CHECK(foot["label"].get<std::string>() == "footage");
    // Δ mean speed = mean(1.1 v) − mean(v), to rounding (1e-12 relative).
    CHECK(foot["speed"]["delta_mean"].get<double>() == doctest::Approx((footSum - simSum) / n).epsilon(1e-12));
    CHECK(foot["elevation"]["n"].get<int64_t>() == 0);
    CHECK(j["designs"][0]["elevation"]["n"].get<int64_t>() == 4);
    CHECK(foot["capture"].is_null());
    const std::string md = slurp(dir + "/cmp/compare.md");
    CHECK(md.find("not observed") != std::string::npos);
    // The run folder was used as it is, not run again.
    CHECK_FALSE(fs::exists(dir + "/cmp/sim"));
}

TEST_CASE("compare: a folder without metrics is an error that says what compare takes") {
    const std::string dir = "build/test_out/compare_bad";
    rasp::ensureDirectory(dir);
    rasp::CompareOptions o;
    o.scenes = {dir, dir};
    o.outDir = dir + "/cmp";
    o.quiet = true;
    CHECK_THROWS_WITH_AS(rasp::compareCommand(o), doctest::Contains("without metrics.json and metrics.csv"),
                         rasp::InputError);
}
