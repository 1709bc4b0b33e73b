// `sandbox sweep` end to end on the tiny sweep (scenes/sweeps/tiny.yaml: 3 parameters one-at-a-time,
// 2 random fills, 14 cases of a 40-particle bounce scene that runs in a fraction of a second):
//  - the analysis files do not depend on how the cases were run: -j 1, -j 2 and `mpirun -np 2` write
//    byte-identical cases.csv and sensitivity.json (the DEM is deterministic for a given input and seed);
//  - a sweep stopped after some cases (--max-cases) and then killed with SIGTERM while cases run, then run
//    again, does not rerun the finished cases, continues the interrupted ones from their restart files and
//    ends with the same sensitivity.json as the uninterrupted sweep;
//  - a case that fails at run time is reported and left out, the others are analysed;
//  - sweep-file errors name the file, line and key.
// The physics check: the bounce speed grows with the particle-tool restitution (the rebound normal speed
// is e v_n for a single impact), so the velocity metric at e_pt = 0.85 exceeds that at 0.45 in every
// repeat, and the restitution ranks first on it.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "sandbox/sweep/sweep_command.h"
#include "sandbox/sweep/sweep_file.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using rasp::test::slurp;

const std::string kTiny = std::string(RASP_SOURCE_DIR) + "/scenes/sweeps/tiny.yaml";
const std::string kBounce = std::string(RASP_SOURCE_DIR) + "/scenes/sweeps/bounce.yaml";

int sweep(const std::string& file, const std::string& out, int jobs, int maxCases = 0) {
    rasp::SweepOptions o;
    o.sweepPath = file;
    o.outDir = out;
    o.jobs = jobs;
    o.maxCases = maxCases;
    o.sandboxExe = RASP_SANDBOX_EXE;
    o.plots = false;
    o.quiet = true;
    return rasp::sweepCommand(o);
}

std::vector<std::map<std::string, std::string>> readCsv(const std::string& path) {
    std::stringstream in(slurp(path));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    {
        std::stringstream h(line);
        std::string c;
        while (std::getline(h, c, ',')) header.push_back(c);
    }
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::stringstream r(line);
        std::string c;
        std::map<std::string, std::string> row;
        for (size_t k = 0; k < header.size() && std::getline(r, c, ','); ++k) row[header[k]] = c;
        rows.push_back(row);
    }
    return rows;
}

}  // namespace

TEST_CASE("tiny sweep: the same tables with -j 1, -j 2 and mpirun -np 2, and restitution drives the bounce speed") {
    rasp::test::TempDir tmp("sweep_tiny");
    const std::string a = tmp / "j1";
    REQUIRE(sweep(kTiny, a, 1) == 0);
    const rasp::Json rep = rasp::readJsonFile(a + "/sensitivity.json");
    CHECK(rep["cases"].get<int64_t>() == 14);  // base + 3 parameters x 2 levels = 7 points, x 2 seeds
    CHECK(rep["failed_cases"].size() == 0);
    CHECK(rep["ranking"][0]["parameter"].get<std::string>() == "pt_restitution");

    // Physics: for every seed, the mean bounce speed rises with e_pt (0.45 -> 0.65 -> 0.85).
    const auto rows = readCsv(a + "/cases.csv");
    REQUIRE(rows.size() == 14);
    std::map<std::string, double> v;  // "restitution,seed" -> velocity, at base friction
    for (const auto& r : rows)
        if (r.at("pt_friction") == "0.154" && r.at("pp_friction") == "0.5")
            v[r.at("pt_restitution") + "," + r.at("repeat")] = std::stod(r.at("velocity"));
    for (const char* rep : {"0", "1"}) {
        CHECK(v.at(std::string("0.45,") + rep) < v.at(std::string("0.65,") + rep));
        CHECK(v.at(std::string("0.65,") + rep) < v.at(std::string("0.85,") + rep));
    }
    // Every case folder holds a complete run.
    for (const auto& r : rows) CHECK(fs::exists(a + "/cases/" + r.at("case") + "/metrics.json"));

    if (rasp::test::quickMode()) return;  // the sanitizer build runs the sweep once

    const std::string b = tmp / "j2";
    REQUIRE(sweep(kTiny, b, 2) == 0);
    CHECK(slurp(a + "/sensitivity.json") == slurp(b + "/sensitivity.json"));
    CHECK(slurp(a + "/cases.csv") == slurp(b + "/cases.csv"));
    CHECK(slurp(a + "/sensitivity.md") == slurp(b + "/sensitivity.md"));

    // Two MPI ranks, one case at a time each: rank 1 runs the odd cases, rank 0 gathers.
    if (std::system("command -v mpirun > /dev/null 2>&1") != 0) {
        MESSAGE("mpirun not found (apt-get install openmpi-bin): MPI sweep not checked");
        return;
    }
    const std::string c = tmp / "mpi";
    const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 '" +
                            std::string(RASP_SANDBOX_EXE) + "' sweep '" + kTiny + "' -o '" + c +
                            "' --no-plots --quiet > '" + tmp / "mpirun.log" + "' 2>&1";
    REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, slurp(tmp / "mpirun.log"));
    CHECK(slurp(a + "/sensitivity.json") == slurp(c + "/sensitivity.json"));
    CHECK(slurp(a + "/cases.csv") == slurp(c + "/cases.csv"));
    const rasp::Json log = rasp::readJsonFile(c + "/sweep_log.json");
    CHECK(log["ranks"].get<int64_t>() == 2);
    CHECK(log["ran_now"].get<int64_t>() == 14);
}

TEST_CASE("a sweep stopped by --max-cases and then killed resumes without rerunning finished cases, same table") {
    if (rasp::test::quickMode()) return;  // two sweeps of the tiny scene and a kill: Release only
    // Cases of 0.1 s simulated time (about a second each) with restart files every 10 ms, so that the
    // SIGTERM below finds cases running: they save a restart and resume from it (sandbox run --resume).
    const std::vector<std::string> longer = {"time.duration=0.1", "metrics.window.stop=0.1",
                                             "output.restart_interval=0.01"};
    rasp::test::TempDir tmp("sweep_resume");
    const std::string full = tmp / "full", cut = tmp / "cut";
    auto run = [&](const std::string& out, int maxCases) {
        rasp::SweepOptions o;
        o.sweepPath = kTiny;
        o.outDir = out;
        o.overrides = longer;
        o.jobs = 2;
        o.maxCases = maxCases;
        o.sandboxExe = RASP_SANDBOX_EXE;
        o.plots = false;
        o.quiet = true;
        return rasp::sweepCommand(o);
    };
    auto finishedSummaries = [&]() {
        std::map<std::string, std::string> m;  // summary.json holds the run's wall time: a rerun rewrites it
        for (const auto& e : fs::directory_iterator(cut + "/cases")) {
            const std::string s = e.path().string() + "/summary.json";
            if (fs::exists(s) && slurp(s).find("\"status\": \"complete\"") != std::string::npos) m[s] = slurp(s);
        }
        return m;
    };
    REQUIRE(run(full, 0) == 0);

    // 1. Stopped by --max-cases: 4 cases run, no analysis.
    CHECK(run(cut, 4) == 3);
    CHECK_FALSE(fs::exists(cut + "/sensitivity.json"));
    const auto first = finishedSummaries();
    CHECK(first.size() == 4);
    CHECK(rasp::readJsonFile(cut + "/sweep_log.json")["not_run"].get<int64_t>() == 10);

    // 2. The same command as a process, killed with SIGTERM once 3 more cases have finished.
    // argv is built before fork(): the test process may have OpenMP threads, so the child only execs.
    std::vector<std::string> args = {RASP_SANDBOX_EXE, "sweep", kTiny, "-o", cut, "-j", "2", "--no-plots", "--quiet"};
    for (const auto& s : longer) { args.push_back("--set"); args.push_back(s); }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    for (int k = 0; k < 600 && finishedSummaries().size() < 7; ++k) ::usleep(50000);
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    const int killedExit = WEXITSTATUS(status);
    const auto beforeResume = finishedSummaries();
    CHECK(beforeResume.size() >= 7);
    if (killedExit == 0) {
        MESSAGE("the sweep finished before the SIGTERM: the interrupted path was not exercised");
    } else {
        CHECK(killedExit == 130);
    }
    int interrupted = 0;
    for (const auto& e : fs::directory_iterator(cut + "/cases")) {
        const std::string s = e.path().string() + "/summary.json";
        if (fs::exists(s) && slurp(s).find("\"status\": \"interrupted\"") != std::string::npos) ++interrupted;
    }

    // 3. Resume: nothing finished is rerun, interrupted cases continue from their restart files, and the
    // table is byte-identical to the uninterrupted sweep's.
    REQUIRE(run(cut, 0) == 0);
    const rasp::Json log = rasp::readJsonFile(cut + "/sweep_log.json");
    CHECK(log["ran_now"].get<int64_t>() == int64_t(14 - beforeResume.size()));
    for (const auto& [path, text] : beforeResume) CHECK_MESSAGE(slurp(path) == text, path << " was rerun");
    for (const auto& [path, text] : first) CHECK_MESSAGE(slurp(path) == text, path << " was rerun");
    int resumed = 0;
    for (const auto& e : fs::directory_iterator(cut + "/cases"))
        resumed += slurp(e.path().string() + "/summary.json").find("resumed_from_step") != std::string::npos;
    CHECK(resumed == interrupted);
    CHECK(slurp(full + "/sensitivity.json") == slurp(cut + "/sensitivity.json"));
    CHECK(slurp(full + "/cases.csv") == slurp(cut + "/cases.csv"));
}

TEST_CASE("a case that fails at run time is reported and the other cases are analysed") {
    // Particle Young's modulus 5e11 Pa: the scene parses, but its Rayleigh time is ~300 times shorter and
    // the fixed dt fails the time-step check when the case builds its world (exit code 2).
    rasp::test::TempDir tmp("sweep_fail");
    const std::string file = tmp / "fail.yaml";
    rasp::writeFileAtomic(file, "base_scene: " + kBounce + "\nmethod: oat\nparameters:\n"
                                "  pt_restitution: {key: interactions.1.restitution, levels: [0.85]}\n"
                                "  particle_E: {key: materials.zirconia.youngs_modulus, levels: [5.0e11]}\n"
                                "metrics:\n  velocity: metrics.speed.mean\n");
    REQUIRE(sweep(file, tmp / "out", 2) == 0);
    const rasp::Json rep = rasp::readJsonFile(tmp / "out/sensitivity.json");
    REQUIRE(rep["failed_cases"].size() == 1);
    CHECK(rep["failed_cases"][0]["case"].get<std::string>() == "0002_p002_r0");
    CHECK(rep["failed_cases"][0]["exit_code"].get<int64_t>() == 2);
    CHECK(rep["failed_cases"][0]["message"].get<std::string>().find("dt") != std::string::npos);
    CHECK(rep["index"]["mean"][0][0].is_number());  // restitution: analysed
    CHECK(rep["index"]["mean"][1][0].is_null());    // E: no level ran
    CHECK(slurp(tmp / "out/sensitivity.md").find("Failed cases") != std::string::npos);
}

TEST_CASE("sweep file errors name the file, line and key") {
    rasp::test::TempDir tmp("sweep_errors");
    auto errorOf = [&](const std::string& text) {
        const std::string file = tmp / "s.yaml";
        rasp::writeFileAtomic(file, "base_scene: " + kBounce + "\n" + text);
        try {
            rasp::loadSweep(file);
        } catch (const rasp::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string good = "parameters:\n  e: {key: interactions.1.restitution, levels: [0.4]}\n"
                             "metrics:\n  v: metrics.speed.mean\n";
    CHECK(errorOf("method: oat\n" + good) == "no error");
    const std::string typo = errorOf("method: oat\nrepeat: {seeds: [1]}\n" + good);
    CHECK(typo.find("s.yaml:3") != std::string::npos);
    CHECK(typo.find("did you mean 'repeats'") != std::string::npos);
    const std::string noKey = errorOf("method: oat\nparameters:\n  e: {key: interactions.1.restitutoin, levels: [0.4]}\n"
                                      "metrics:\n  v: metrics.speed.mean\n");
    CHECK(noKey.find("s.yaml:4 (parameters.e.key)") != std::string::npos);
    CHECK(noKey.find("interactions.1.restitutoin") != std::string::npos);
    const std::string ranged = "parameters:\n  e: {key: interactions.1.restitution, range: [0.4, 0.8]}\n"
                               "metrics:\n  v: metrics.speed.mean\n";
    CHECK(errorOf("method: morris\nmorris: {trajectories: 4, levels: 4, seed: 1}\n" + ranged) == "no error");
    const std::string morrisLevels = errorOf("method: morris\nmorris: {trajectories: 4, levels: 3, seed: 1}\n" + ranged);
    CHECK(morrisLevels.find("even") != std::string::npos);
    const std::string noRange = errorOf("method: sobol\nsobol: {samples: 8, seed: 1}\n" + good);
    CHECK(noRange.find("levels are for method 'oat'") != std::string::npos);
}
