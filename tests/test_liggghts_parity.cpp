// Parity of our engine and LIGGGHTS 3.8 through the whole round trip of issue 22: `sandbox export
// liggghts`, `mpirun -np 2 liggghts`, `sandbox import liggghts`, and the same analyses of both run
// folders. Skipped (with a message) where liggghts or mpirun is not installed.
//
// What each comparison can expect: both codes integrate the same equations (Hertz with tangential
// history and EPSD2, the normal force clamped at zero, the damping of our clamped-law β: docs/scale-out.md,
// "Restitution") with velocity Verlet at the same dt, but not the same round-off and not quite the same
// discrete contact detection, so a single impact agrees to the time-step error of the integration, and a
// granular flow (chaotic) only in its statistics.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <string>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/core/subprocess.h"
#include "sandbox/interop/liggghts_commands.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"

namespace rasp {
namespace {

/// The program on PATH, or "" (the test then skips).
std::string onPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::stringstream ss(path ? path : "");
    for (std::string d; std::getline(ss, d, ':');) {
        const std::filesystem::path p = std::filesystem::path(d) / name;
        if (!d.empty() && ::access(p.c_str(), X_OK) == 0) return p.string();
    }
    return "";
}

bool liggghtsMissing() {
    if (!onPath("liggghts").empty() && !onPath("mpirun").empty()) return false;
    MESSAGE("skipped: liggghts or mpirun is not on PATH (tools/setup_deps.sh installs the Debian package liggghts)");
    return true;
}

struct RoundTrip {
    std::string ours, theirs;  ///< our run folder, the imported LIGGGHTS run folder
    Json oursSummary, theirsSummary;
};

/// Our run of the scene, and the scene exported, run on two MPI ranks and imported.
RoundTrip roundTrip(const test::TempDir& tmp, const std::string& scene, const std::vector<std::string>& sets) {
    RoundTrip r;
    r.ours = tmp / "ours";
    r.theirs = tmp / "theirs";
    const std::string deck = tmp / "deck";
    REQUIRE(test::runQuiet(scene, r.ours, sets) == 0);
    LiggghtsExportOptions e;
    e.scenePath = scene;
    e.outDir = deck;
    e.overrides = sets;
    e.quiet = true;
    REQUIRE(exportLiggghts(e) == 0);
    // --oversubscribe: CI machines have 2 cores, and may have fewer free slots; we run as root in CI.
    // The screen output is discarded here, not switched off: LIGGGHTS 3.8 crashes reading a mesh with
    // `-screen none` (it prints the mesh summary to a null screen).
    const ExitStatus st = runProgram({"mpirun", "-np", "2", "--oversubscribe", "--allow-run-as-root", "liggghts", "-in",
                                      deck + "/in.liggghts", "-log", deck + "/log.liggghts", "-var", "d", deck},
                                     ChildStdout::Discard);
    REQUIRE_MESSAGE(st.ok(), describeExit("mpirun liggghts", st) << "; see " << deck << "/log.liggghts");
    LiggghtsImportOptions i;
    i.exportDir = deck;
    i.outDir = r.theirs;
    i.plots = false;
    i.quiet = true;
    REQUIRE(importLiggghts(i) == 0);
    r.oursSummary = readJsonFile(r.ours + "/summary.json");
    r.theirsSummary = readJsonFile(r.theirs + "/summary.json");
    return r;
}

struct State {
    Vec3 x, v, w;
    double r;
};
std::vector<State> finalParticles(const std::string& runDir) {
    std::ifstream f(runDir + "/particles_final.csv");
    REQUIRE(f.good());
    std::string line;
    std::getline(f, line);
    std::vector<State> out;
    while (std::getline(f, line)) {
        double c[11];
        REQUIRE(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &c[0], &c[1], &c[2], &c[3], &c[4], &c[5],
                            &c[6], &c[7], &c[8], &c[9], &c[10]) == 11);
        out.push_back({Vec3(c[1], c[2], c[3]), Vec3(c[4], c[5], c[6]), Vec3(c[7], c[8], c[9]), c[10]});
    }
    return out;
}

/// Mean of torque · axis of `tool` over the tool_loads.csv rows after time t0 (weighted by their samples).
double meanAxialTorque(const std::string& runDir, const std::string& tool, const Vec3& axis, double t0) {
    std::ifstream f(runDir + "/tool_loads.csv");
    REQUIRE(f.good());
    std::string line;
    std::getline(f, line);
    double sum = 0, n = 0;
    while (std::getline(f, line)) {
        std::stringstream ss(line);
        std::string cell[9];
        for (auto& c : cell) std::getline(ss, c, ',');
        if (cell[1] != tool || std::stod(cell[0]) <= t0) continue;
        const double s = std::stod(cell[8]);
        sum += s * Vec3(std::stod(cell[5]), std::stod(cell[6]), std::stod(cell[7])).dot(axis);
        n += s;
    }
    REQUIRE(n > 0);
    return sum / n;
}

constexpr double kPi = 3.14159265358979323846;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

}  // namespace

TEST_CASE("liggghts parity: drop test restitution (scenes/drop_test.yaml)") {
    if (liggghtsMissing()) return;
    test::TempDir tmp("liggghts_drop");
    // The 50 mm fall (101 000 steps) would cost LIGGGHTS on two ranks a minute of MPI round trips; the
    // sphere starts instead 3 µm above the plate at the free-fall speed from 50 mm, sqrt(2 g h), and the
    // run ends 0.3 ms later, after the 71 µs contact.
    const double v0 = std::sqrt(2 * 9.81 * 0.05);
    const RoundTrip r = roundTrip(tmp, "scenes/drop_test.yaml",
                                  {"particles.0.list.spheres.0.position=[0, 0, 0.000503]",
                                   "particles.0.list.spheres.0.velocity=[0, 0, " + std::to_string(-v0) + "]",
                                   "time.duration=0.0003", "output.vtk_interval=0.0001", "output.restart_interval=0"});
    const Json& a = r.oursSummary["experiment"];
    const Json& b = r.theirsSummary["experiment"];
    REQUIRE(b["complete"].get<double>() == 1);
    const double eOurs = a["restitution"].get<double>(), eTheirs = b["restitution"].get<double>();
    MESSAGE("drop test e: ours " << eOurs << ", LIGGGHTS " << eTheirs << " (input 0.65)");
    // Tolerance ±0.005: the drop test's own tolerance in the study (Riccobono et al., section 5.2, and
    // tests/test_calibration.cpp) against the scene's input e_pt = 0.65, the independent reference; 67
    // steps per contact make the discrete-time error of either code a few 1e-4 in e.
    CHECK(std::abs(eTheirs - 0.65) <= 0.005);
    CHECK(std::abs(eTheirs - eOurs) <= 0.005);
    // both see the impact at the start speed (gravity adds 3e-5 m/s over the 3 µm gap)
    CHECK(std::abs(b["impact_speed"].get<double>() - a["impact_speed"].get<double>()) <= 1e-6);
}

TEST_CASE("liggghts parity: Chung & Ooi test 4, oblique impact at 45 degrees (scenes/chung_ooi/)") {
    if (liggghtsMissing()) return;
    test::TempDir tmp("liggghts_co4");
    const RoundTrip r = roundTrip(tmp, "scenes/chung_ooi/test4_oblique_al_oxide_45deg.yaml", {});
    const State a = finalParticles(r.ours).at(0), b = finalParticles(r.theirs).at(0);
    const double v = 3.9, c = std::cos(kPi / 4), s = std::sin(kPi / 4);
    // Rigid-body impulse theory for a sliding impact (Chung & Ooi 2011, test 4; Maw, Barber & Fawcett
    // 1976), with the lever-arm correction of the scene file's header: e_n = 0.98 (input),
    // e_t = v_t'/v_t = 1 − μ(1+e) cot θ = 0.81784, ω' = 501.31 rad/s. 1 %: the tolerance of
    // tests/test_chung_ooi_scenes.cpp for the same quantities (1000 steps per contact).
    for (const State* p : {&a, &b}) {
        CHECK(std::abs(p->v.z() / (v * c) - 0.98) <= 0.01 * 0.98);
        CHECK(std::abs(p->v.x() / (v * s) - 0.81784) <= 0.01 * 0.81784);
        CHECK(std::abs(p->w.y() - 501.31) <= 0.01 * 501.31);
    }
    MESSAGE("test 4: e_n ours " << a.v.z() / (v * c) << ", LIGGGHTS " << b.v.z() / (v * c) << "; e_t ours " << a.v.x() / (v * s)
                                << ", LIGGGHTS " << b.v.x() / (v * s) << "; omega' ours " << a.w.y() << ", LIGGGHTS " << b.w.y()
                                << " rad/s");
    // The two codes against each other: 0.2 %, a fifth of the 1 % above: the same model at the same
    // 1000 steps per contact leaves only round-off and the contact's first and last step.
    CHECK(rel(a.v.z(), b.v.z()) <= 2e-3);
    CHECK(rel(a.v.x(), b.v.x()) <= 2e-3);
    CHECK(rel(a.w.y(), b.w.y()) <= 2e-3);
}

namespace {

double meanHeight(const std::vector<State>& ps) {
    double z = 0;
    for (const State& p : ps) z += p.x.z();
    return z / double(ps.size());
}

/// Lines of a text file (the same tool_loads.csv format in both folders is part of what is tested).
size_t lineCount(const std::string& path) {
    std::ifstream f(path);
    size_t n = 0;
    for (std::string l; std::getline(f, l);) ++n;
    return n;
}

}  // namespace

TEST_CASE("liggghts parity: a small cutter scene, torque and flow metrics (scenes/liggghts/paddle_small.yaml)") {
    if (liggghtsMissing()) return;
    if (test::quickMode()) {  // the sanitizer build: our 6 M particle-steps would take minutes there
        MESSAGE("skipped: RASP_TEST_QUICK is set (the Release build runs this test)");
        return;
    }
    test::TempDir tmp("liggghts_paddle");
    const RoundTrip r = roundTrip(tmp, "scenes/liggghts/paddle_small.yaml", {});
    // The imported folder has our run's files, in our formats: one tool_loads.csv row per tool and load
    // interval, the VTK series, metrics.json.
    CHECK(lineCount(r.theirs + "/tool_loads.csv") == lineCount(r.ours + "/tool_loads.csv"));
    CHECK(lineCount(r.theirs + "/particles.pvd") == lineCount(r.ours + "/particles.pvd"));
    CHECK(r.theirsSummary["particles"] == r.oursSummary["particles"]);
    const Json mo = readJsonFile(r.ours + "/metrics.json"), ml = readJsonFile(r.theirs + "/metrics.json");

    // A granular flow is chaotic: the two codes' trajectories agree for the first few milliseconds of
    // the paddle's turn (the load rows at 41-46 ms agree to a few per cent) and then part, as two runs of
    // our own code with different fill seeds do. What must agree is the statistics, to within the spread
    // of those seeds. Measured with our engine over fill seeds 22-26 (relative standard deviations):
    // mean paddle torque 10 %, cuttings 10 %, their mean speed 4.5 %, mean elevation 1.8 deg, mean final
    // height 1.6 %. The tolerances are three of those standard deviations.
    const Vec3 axis(0, 1, 0);
    const double tq = meanAxialTorque(r.ours, "paddle", axis, 0.04), tl = meanAxialTorque(r.theirs, "paddle", axis, 0.04);
    const double no = mo["cuttings"]["count"].get<double>(), nl = ml["cuttings"]["count"].get<double>();
    const double so = mo["metrics"]["speed"]["mean"].get<double>(), sl = ml["metrics"]["speed"]["mean"].get<double>();
    const double eo = mo["metrics"]["elevation"]["mean"].get<double>(), el = ml["metrics"]["elevation"]["mean"].get<double>();
    const double zo = meanHeight(finalParticles(r.ours)), zl = meanHeight(finalParticles(r.theirs));
    MESSAGE("paddle: mean torque ours " << tq << " N m, LIGGGHTS " << tl << "; cuttings " << no << " / " << nl << "; mean speed "
                                        << so << " / " << sl << " m/s; mean elevation " << eo << " / " << el
                                        << " deg; mean height " << zo << " / " << zl << " m");
    CHECK(tq < 0);  // the bed resists the turn (positive rpm about +y)
    CHECK(rel(tq, tl) <= 0.30);
    CHECK(rel(no, nl) <= 0.30);
    CHECK(rel(so, sl) <= 0.15);
    CHECK(std::abs(eo - el) <= 6.0);
    CHECK(rel(zo, zl) <= 0.05);
}

}  // namespace rasp
