// End-to-end checks of `sandbox run`: outputs, determinism of particles_final.csv, and restart
// equivalence (interrupt at half time, --resume, compare with the uninterrupted run byte for byte).
#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/json.h"
#include "sandbox/run/run_command.h"
#include "tests/run_helpers.h"
#include "tests/study_materials.h"

namespace {

using rasp::test::slurp;

/// 400 spheres falling into a box onto a slowly turning paddle (a box tool): friction, rolling
/// resistance, particle–particle and particle–mesh contacts with history, neighbour-list rebuilds.
const std::string kScene = std::string(R"(
name: outputs_check
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time: {dt: 1.2e-6, duration: 0.012}
)") + rasp::test::kStudyMaterialsYaml + R"(particles:
  - fill:
      material: zirconia
      box: {min: [-0.006, -0.006, 0.0], max: [0.006, 0.006, 0.012]}
      count: 400
      radius: {uniform: {min: 4.0e-4, max: 5.0e-4}}
      seed: 7
      velocity: [0, 0, -0.3]
tools:
  - {name: floor, material: al6061, plane: {normal: [0, 0, 1]}, position: [0, 0, -0.001]}
  - {name: wx0, material: al6061, plane: {normal: [1, 0, 0]}, position: [-0.006, 0, 0]}
  - {name: wx1, material: al6061, plane: {normal: [-1, 0, 0]}, position: [0.006, 0, 0]}
  - {name: wy0, material: al6061, plane: {normal: [0, 1, 0]}, position: [0, -0.006, 0]}
  - {name: wy1, material: al6061, plane: {normal: [0, -1, 0]}, position: [0, 0.006, 0]}
  - name: paddle
    material: al6061
    box: {size: [0.008, 0.001, 0.002]}
    position: [0, 0, 0.0005]
    motion:
      rotation: {rpm: 300, axis: [0, 0, 1], center: [0, 0, 0]}
output: {vtk_interval: 0.003, restart_interval: 0.003, load_interval: 0.0006}
)";

std::string writeScene(const std::string& dir) {
    rasp::ensureDirectory(dir);
    const std::string p = dir + "/scene.yaml";
    rasp::writeFileAtomic(p, kScene);
    return p;
}

int run(const std::string& scene, const std::string& out, std::vector<std::string> sets, bool resume) {
    return rasp::test::runQuiet(scene, out, std::move(sets), resume);
}

}  // namespace

TEST_CASE("run writes summary, final CSV, VTK series, tool loads and restarts") {
    const std::string dir = "build/test_out/outputs";
    const std::string scene = writeScene(dir);
    REQUIRE(run(scene, dir + "/a", {}, false) == 0);
    const rasp::Json s = rasp::readJsonFile(dir + "/a/summary.json");
    CHECK(s["particles"].get<double>() == 400);
    CHECK(s["steps"].get<double>() == 10000);
    CHECK(s["dt"].get<double>() == 1.2e-6);
    CHECK(s["particle_steps_per_second"].get<double>() > 0);
    CHECK(s["git_version"].get<std::string>().size() > 0);
    const std::string csv = slurp(dir + "/a/particles_final.csv");
    CHECK(csv.rfind("id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n", 0) == 0);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 401);
    // 5 VTK outputs (t = 0, 3, 6, 9, 12 ms) listed in the collection.
    const std::string pvd = slurp(dir + "/a/particles.pvd");
    CHECK(pvd.find("vtk/particles_000005000.vtp") != std::string::npos);
    size_t count = 0;
    for (size_t p = pvd.find("<DataSet"); p != std::string::npos; p = pvd.find("<DataSet", p + 1)) ++count;
    CHECK(count == 5);
    CHECK(slurp(dir + "/a/tool_paddle.pvd").find("vtk/tool_paddle_000002500.vtp") != std::string::npos);
    // Tool loads: header + 20 rows per tool (every 0.6 ms), 6 tools.
    const std::string loads = slurp(dir + "/a/tool_loads.csv");
    CHECK(loads.rfind("time,tool,fx,fy,fz,tx,ty,tz,samples\n", 0) == 0);
    CHECK(std::count(loads.begin(), loads.end(), '\n') == 1 + 20 * 6);
}

TEST_CASE("the same scene twice gives a bit-identical particles_final.csv") {
    const std::string dir = "build/test_out/determinism";
    const std::string scene = writeScene(dir);
    REQUIRE(run(scene, dir + "/a", {"time.duration=0.006"}, false) == 0);
    REQUIRE(run(scene, dir + "/b", {"time.duration=0.006"}, false) == 0);
    CHECK(slurp(dir + "/a/particles_final.csv") == slurp(dir + "/b/particles_final.csv"));
    CHECK(slurp(dir + "/a/tool_loads.csv") == slurp(dir + "/b/tool_loads.csv"));
}

TEST_CASE("a run resumed from its restart equals the uninterrupted run byte for byte") {
    const std::string dir = "build/test_out/restart";
    const std::string scene = writeScene(dir);
    REQUIRE(run(scene, dir + "/full", {}, false) == 0);
    // Stopped at 6.6 ms (between output times; it leaves a restart there), then resumed to the full
    // duration: the continued run must not see the final output the short run wrote at 6.6 ms.
    REQUIRE(run(scene, dir + "/cut", {"time.duration=0.0066"}, false) == 0);
    REQUIRE(run(scene, dir + "/cut", {}, true) == 0);
    CHECK(slurp(dir + "/full/particles_final.csv") == slurp(dir + "/cut/particles_final.csv"));
    CHECK(slurp(dir + "/full/tool_loads.csv") == slurp(dir + "/cut/tool_loads.csv"));
    CHECK(slurp(dir + "/full/particles.pvd") == slurp(dir + "/cut/particles.pvd"));
    CHECK(slurp(dir + "/full/vtk/particles_000010000.vtp") == slurp(dir + "/cut/vtk/particles_000010000.vtp"));
}
