// `sandbox compare --beds N` (sandbox/compare/bed_spread.cpp): every design runs on the same N bed
// realisations, each made once and cached, and each change carries a Student-t interval over the N
// paired per-bed differences. The expected numbers are recomputed here from the runs' own metrics.csv
// rows and a published t-table value (t_{0.975, 2} = 4.303, Student 1908; e.g. Fisher & Yates, Table III),
// not from the statistics code under test.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/cli/command_line.h"
#include "sandbox/compare/compare_command.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "tests/run_helpers.h"
#include "tests/study_materials.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;

// The "bed": 24 spheres filled at random into a box and launched upwards; its realisations differ in
// where the fill put them (fill seed + k).
const std::string kBed = std::string(R"(
name: tiny_bed
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, 0]
time: {dt: 1.0e-5, duration: 1.0e-5, max_rayleigh_fraction: 0.5, min_steps_per_contact: 1}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - fill:
      material: zirconia
      box: {min: [-0.01, -0.01, -0.006], max: [0.01, 0.01, 0.004]}
      count: 24
      radius: 5.0e-4
      seed: 7
      velocity: [0.3, 0, 1.6]
output: {vtk_interval: 0, restart_interval: 0}
)";

const std::string kDesign = std::string(R"(
name: tiny_design
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time: {dt: 1.0e-5, duration: 0.02, max_rayleigh_fraction: 0.5, min_steps_per_contact: 1}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - file: {material: zirconia, scene: bed.yaml}
metrics:
  window: {start: 0.0, stop: 0.02}
  surface: {point: [0, 0, 0.01], normal: [0, 0, 1]}
  frame: {forward: [1, 0, 0], up: [0, 0, 1]}
  cup: {region: {min: [-0.01, -0.01, 0.015], max: [0.01, 0.01, 0.025]}}
  ground_height: -0.01
output: {plots: false, vtk_interval: 0, restart_interval: 0}
)";

// The other design: the same launch under a stronger gravity (slower at the plane).
const std::string kHeavy = R"(extends: design.yaml
set:
  name: tiny_heavy
  gravity: [0, 0, -40]
)";

double meanSpeed(const std::string& metricsCsv) {
    std::istringstream in(rasp::test::slurp(metricsCsv));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> head;
    {
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) head.push_back(c);
    }
    size_t col = 0;
    while (col < head.size() && head[col] != "speed") ++col;
    REQUIRE(col < head.size());
    double sum = 0;
    int n = 0;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string c;
        for (size_t k = 0; k <= col; ++k) std::getline(ss, c, ',');
        sum += std::stod(c);
        ++n;
    }
    REQUIRE(n > 0);
    return sum / n;
}

size_t bedsCached(const std::string& cache) {
    size_t n = 0;
    if (fs::exists(cache + "/beds"))
        for (const auto& e : fs::directory_iterator(cache + "/beds"))
            if (fs::exists(e.path() / "particles_final.csv")) ++n;
    return n;
}

}  // namespace

TEST_CASE("compare --beds 3 runs each design on 3 cached beds and gives Student-t intervals over the paired beds") {
    rasp::test::TempDir tmp("compare_beds");
    const std::string cache = tmp / "cache";
    setenv("RASP_CACHE_DIR", cache.c_str(), 1);
    rasp::writeFileAtomic(tmp / "bed.yaml", kBed);
    rasp::writeFileAtomic(tmp / "design.yaml", kDesign);
    rasp::writeFileAtomic(tmp / "heavy.yaml", kHeavy);
    rasp::CompareOptions o;
    o.scenes = {tmp / "design.yaml", tmp / "heavy.yaml"};
    o.outDir = tmp / "cmp";
    o.beds = 3;
    o.resamples = 200;
    o.quiet = true;
    REQUIRE(rasp::compareCommand(o) == 0);
    CHECK(bedsCached(cache) == 3);  // realisations 0, 1, 2: one bed each, shared by both designs

    // The realisations are different beds: their first particle starts elsewhere.
    const std::string b0 = rasp::test::slurp(o.outDir + "/tiny_design/bed_0/metrics.csv");
    const std::string b1 = rasp::test::slurp(o.outDir + "/tiny_design/bed_1/metrics.csv");
    CHECK(b0 != b1);

    const rasp::Json r = rasp::readJsonFile(o.outDir + "/compare.json");
    REQUIRE(r["beds"]["count"].get<int>() == 3);
    const rasp::Json& q = r["beds"]["quantities"]["speed_mean"];
    std::vector<double> diff;
    for (int k = 0; k < 3; ++k) {
        const std::string bed = "/bed_" + std::to_string(k) + "/metrics.csv";
        const double a = meanSpeed(o.outDir + "/tiny_design" + bed), b = meanSpeed(o.outDir + "/tiny_heavy" + bed);
        CHECK(q["designs"][0]["per_bed"][k].get<double>() == doctest::Approx(a).epsilon(1e-12));
        CHECK(q["designs"][1]["per_bed"][k].get<double>() == doctest::Approx(b).epsilon(1e-12));
        diff.push_back(b - a);
    }
    const double m = (diff[0] + diff[1] + diff[2]) / 3;
    double ss = 0;
    for (double d : diff) ss += (d - m) * (d - m);
    const double half = 4.303 * std::sqrt(ss / 2) / std::sqrt(3.0);  // t_{0.975,2} s/√n
    const rasp::Json& d = q["deltas"][0];
    CHECK(d["delta"].get<double>() == doctest::Approx(m).epsilon(1e-12));
    CHECK(d["delta_ci"][0].get<double>() == doctest::Approx(m - half).epsilon(1e-3));
    CHECK(d["delta_ci"][1].get<double>() == doctest::Approx(m + half).epsilon(1e-3));
    CHECK(m < 0);  // stronger gravity: slower at the plane
    const std::string md = rasp::test::slurp(o.outDir + "/compare.md");
    CHECK(md.find("## Across 3 beds") != std::string::npos);
    CHECK(md.find("bed/run") != std::string::npos);

    // A second comparison reuses the cached beds (none is made again) and reruns nothing with --reuse.
    const auto stamp = fs::last_write_time(o.outDir + "/tiny_design/bed_2/metrics.json");
    o.reuse = true;
    REQUIRE(rasp::compareCommand(o) == 0);
    CHECK(bedsCached(cache) == 3);
    CHECK(fs::last_write_time(o.outDir + "/tiny_design/bed_2/metrics.json") == stamp);
    unsetenv("RASP_CACHE_DIR");
}

TEST_CASE("compare --beds: a value that cannot give an interval, or a design without a bed scene, is an error naming --beds") {
    rasp::test::TempDir tmp("compare_beds_err");
    rasp::writeFileAtomic(tmp / "bed.yaml", kBed);
    rasp::writeFileAtomic(tmp / "design.yaml", kDesign);
    rasp::writeFileAtomic(tmp / "heavy.yaml", kHeavy);
    rasp::CompareOptions o;
    o.scenes = {tmp / "design.yaml", tmp / "heavy.yaml"};
    o.outDir = tmp / "cmp";
    o.quiet = true;
    for (int n : {0, 2}) {
        o.beds = n;
        CHECK_THROWS_WITH_AS(rasp::compareCommand(o), doctest::Contains("--beds"), rasp::InputError);
    }
    // A scene whose particles are a list has no other realisation.
    std::string listScene = kDesign;
    listScene.replace(listScene.find("  - file: {material: zirconia, scene: bed.yaml}"),
                      std::string("  - file: {material: zirconia, scene: bed.yaml}").size(),
                      "  - list: {material: zirconia, spheres: [{position: [0, 0, 0], radius: 5.0e-4}]}");
    rasp::writeFileAtomic(tmp / "list.yaml", listScene);
    o.scenes = {tmp / "list.yaml", tmp / "heavy.yaml"};
    o.beds = 3;
    CHECK_THROWS_WITH_AS(rasp::compareCommand(o), doctest::Contains("loads no bed scene"), rasp::InputError);
    // From the command line a malformed count is refused by the option parser, naming it.
    rasp::cli::CommandLine cl;
    const rasp::cli::ParseOutcome p = rasp::cli::parseCommandLine(
        {"compare", tmp / "design.yaml", tmp / "heavy.yaml", "-o", tmp / "cmp", "--beds", "x3"}, cl);
    CHECK(!p.run);
    CHECK(p.exitCode == 2);
    CHECK(p.error.find("--beds") != std::string::npos);
}
