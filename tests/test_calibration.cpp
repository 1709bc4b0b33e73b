// The study's two calibration experiments as virtual experiments, run from the shipped scenes through
// the same command a user runs (runScene), reading summary.json.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "sandbox/core/json.h"
#include "sandbox/run/run_command.h"
#include "tests/run_helpers.h"

namespace {

using rasp::test::quickMode;

rasp::Json runAndReadSummary(const std::string& scene, const std::string& out,
                             const std::vector<std::string>& sets = {}) {
    REQUIRE(rasp::test::runQuiet(scene, out, sets) == 0);
    return rasp::readJsonFile(out + "/summary.json");
}

}  // namespace

TEST_CASE("drop test measures the input particle-tool restitution e_pt = 0.65 within 0.005") {
    // Riccobono et al., section 5.2: e_pt = v'/v of a 1 mm zirconia sphere dropped on Al 6061-T6,
    // measured 0.65 ± 0.05; the virtual experiment must return its input e within ±0.005 (issue 2).
    // The reference is the input parameter itself: the damping is fitted to it from a separate ODE
    // (restitution_calibration.cpp), and this measures the full engine (integrator, contact detection,
    // gravity during the 70 µs contact).
    const rasp::Json s = runAndReadSummary("scenes/drop_test.yaml", "build/test_out/drop_test");
    const rasp::Json& e = s["experiment"];
    REQUIRE(e["complete"].get<double>() == 1.0);
    CHECK(e["restitution"].get<double>() == doctest::Approx(0.65).epsilon(0.005 / 0.65));
    // Free fall from 50 mm: v = sqrt(2 g h) = 0.9905 m/s (within the g·dt of one step).
    CHECK(e["impact_speed"].get<double>() == doctest::Approx(std::sqrt(2 * 9.81 * 0.05)).epsilon(1e-3));
}

TEST_CASE("drop test restitution follows the input at other e (0.3 and 0.9)") {
    for (double ein : {0.3, 0.9}) {
        const rasp::Json s = runAndReadSummary("scenes/drop_test.yaml", "build/test_out/drop_test_e",
                                               {"interactions.1.restitution=" + std::to_string(ein),
                                                "time.duration=0.102"});
        CHECK(s["experiment"]["restitution"].get<double>() == doctest::Approx(ein).epsilon(0.005 / ein));
    }
}

TEST_CASE("inclined plane measures the particle-tool friction mu_pt = 0.154 within 0.003" *
          doctest::skip(quickMode())) {
    // Riccobono et al., section 5.2: μ_pt = tan θ at incipient motion of a plate with three glued
    // particles, measured 0.154 ± 0.003. Reference for the virtual experiment: Coulomb's law, a rigid
    // block on a plane slides when tan θ = μ (docs/physics.md, "LIGGGHTS on this machine type": 8.75° holds, 9° slides).
    // Skipped in the sanitizer run (1.4 million steps).
    const rasp::Json s = runAndReadSummary("scenes/inclined_plane.yaml", "build/test_out/inclined_plane");
    const rasp::Json& e = s["experiment"];
    REQUIRE(e["complete"].get<double>() == 1.0);
    CHECK(e["friction_coefficient"].get<double>() == doctest::Approx(0.154).epsilon(0.003 / 0.154));
    CHECK(s["status"].get<std::string>() == "complete (experiment finished)");
}
