// End to end: the Dual-Rasp preview scene (scenes/dual_rasp_preview.yaml) cuts the pre-settled bed.
// Checked against what must hold whatever the calibration: cuttings exist and rise through the gap, the
// particles resist the cutters (torque against the spin, so the drive does positive work), no particle
// is lost or duplicated (the world never deletes spheres, so this checks that none tunnelled through the
// floor or blew up), and a rerun is bit-identical (determinism).
//
// The bed is made once and cached in build/test_out/cache (sandbox/run/bed_cache.h; 2–3 min the first time;
// the second test waits for it on the cache lock). The
// preview takes about a minute; the determinism rerun shortens it to 6 ms. Skipped with
// RASP_TEST_QUICK (the sanitizer build is ~20x slower).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/run/run_command.h"
#include "tests/run_helpers.h"

namespace {

using rasp::test::quickMode;
using rasp::test::slurp;

std::vector<std::vector<std::string>> csvRows(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::stringstream in(slurp(path));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::vector<std::string> c;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) c.push_back(cell);
        rows.push_back(c);
    }
    return rows;
}

int run(const std::string& out, std::vector<std::string> sets) {
    // The tests keep their bed out of the user's cache (unless told otherwise), in the build tree.
    setenv("RASP_CACHE_DIR", "build/test_out/cache", 0);
    return rasp::test::runQuiet("scenes/dual_rasp_preview.yaml", out, std::move(sets));
}

}  // namespace

TEST_CASE("the Dual-Rasp preview throws cuttings up through the gap, the cutters feel resisting torque, "
          "no particle is lost" * doctest::skip(quickMode())) {
    const std::string dir = "build/test_out/dual_rasp/preview";
    REQUIRE(run(dir, {"output.plots=false"}) == 0);
    const rasp::Json m = rasp::readJsonFile(dir + "/metrics.json");
    const rasp::Json s = rasp::readJsonFile(dir + "/summary.json");

    // Cuttings are produced, and every one crossed z = 38 mm upwards between the cutter axes.
    const auto rows = csvRows(dir + "/metrics.csv");
    const int64_t n = m["cuttings"]["count"].get<int64_t>();
    CHECK(n >= 20);
    REQUIRE(rows.size() == size_t(n));
    int left = 0, right = 0;
    for (const auto& r : rows) {
        const double x = std::stod(r[2]), z = std::stod(r[4]), vz = std::stod(r[7]);
        CHECK(vz > 0);
        CHECK(std::abs(z - 0.038) < 1e-4);
        CHECK(std::abs(x) <= 0.012);
        (x < 0 ? left : right)++;
    }
    // Both cutters feed the flow (the scene is mirror-symmetric about x = 0).
    CHECK(left > 0);
    CHECK(right > 0);
    // The flow is thrown upward: the median elevation is above 45 deg.
    CHECK(m["metrics"]["elevation"]["percentiles"]["50"].get<double>() > 45.0);

    // The bed resists the cutting: torque about the spin direction is negative, the drive power positive.
    for (const char* c : {"cutter_left", "cutter_right"}) {
        CAPTURE(c);
        CHECK(m["loads"]["tools"][c]["axis_torque_mean"].get<double>() < 0);
        CHECK(m["loads"]["tools"][c]["drive_power_mean"].get<double>() > 0);
    }

    // No particle lost or duplicated: the final file lists the same number of spheres as the run
    // started with, ids 0..n-1 once each, all finite and above the floor (none tunnelled through it).
    const auto parts = csvRows(dir + "/particles_final.csv");
    CHECK(parts.size() == size_t(s["particles"].get<int64_t>()));
    std::set<long> ids;
    for (const auto& p : parts) {
        ids.insert(std::stol(p[0]));
        const double z = std::stod(p[3]);
        CHECK(std::isfinite(z));
        CHECK(z > 0.0);
    }
    CHECK(ids.size() == parts.size());
    CHECK(*ids.rbegin() == long(parts.size()) - 1);
}

TEST_CASE("the Dual-Rasp preview is bit-identical on a rerun" * doctest::skip(quickMode())) {
    const std::string dir = "build/test_out/dual_rasp/rerun";
    const std::vector<std::string> sets = {"time.duration=0.006", "metrics.window.stop=0.006", "output.plots=false"};
    REQUIRE(run(dir + "/a", sets) == 0);
    REQUIRE(run(dir + "/b", sets) == 0);
    CHECK(slurp(dir + "/a/particles_final.csv") == slurp(dir + "/b/particles_final.csv"));
    CHECK(slurp(dir + "/a/metrics.csv") == slurp(dir + "/b/metrics.csv"));
    CHECK(slurp(dir + "/a/tool_loads.csv") == slurp(dir + "/b/tool_loads.csv"));
}
