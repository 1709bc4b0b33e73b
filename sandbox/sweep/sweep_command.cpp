// `sandbox sweep SWEEP.yaml -o OUT`: the sensitivity analysis of a scene's flow metrics to its parameters.
//
// A case is the base scene plus `--set key=value` overrides (the design point's parameter values and the
// repeat's seed), run by a child process `sandbox run BASE -o OUT/cases/NNNN_pPPP_rR --set ...`. Child
// processes rather than in-process runs because a case that crashes, blows up or is killed by the
// out-of-memory killer must not take the sweep with it, and because each case then has its own OpenMP
// thread count and log file. A pool keeps up to `-j` children running.
//
// Resume: before a case starts its folder gets case.json (its overrides). A case is finished when its
// summary.json says "complete" and metrics.json exists (both written atomically by `sandbox run`); a
// re-run of the same command skips those, continues an interrupted case from its restart file
// (`sandbox run --resume`, bit-identical to an uninterrupted run), and reruns failed ones. A folder whose
// case.json names other overrides (the sweep file changed) is an error, not silently reused.
//
// MPI: under mpirun the cases are dealt round-robin to the ranks (case k → rank k mod size); every rank
// runs its own pool of -j children into the shared OUT, reads its cases' metric values, and rank 0
// gathers them (MPI_Gatherv) and writes the analysis. MPI is initialised only when the process was
// started by an MPI launcher, so a plain `sandbox sweep` needs no MPI runtime.
//
// The analysis files (cases.csv, sensitivity.json, sensitivity.md) depend only on the sweep definition
// and the case results, never on -j, the rank count, wall times or the output path, so an interrupted and
// resumed sweep, a -j1 and a -j2 sweep, and an mpirun sweep write byte-identical files. Timing goes to
// sweep_log.json. The design points and the analysis itself are in sandbox/sweep/sweep_report.cpp.
#include "sandbox/sweep/sweep_command.h"

#include <fcntl.h>
#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <exception>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "sandbox/output/plot_script.h"
#include "sandbox/scene/scene.h"
#include "sandbox/sweep/sweep_file.h"
#include "sandbox/sweep/sweep_report.h"

extern char** environ;

namespace rasp {

namespace {
namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::atomic<int> gSweepSignal{0};
void onSweepSignal(int sig) { gSweepSignal = sig; }

/// MPI when launched by mpirun/srun (OpenMPI, PMI, PMIx environment), else a single rank.
struct MpiSession {
    int rank = 0, size = 1;
    bool active = false;
    MpiSession() {
        if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK")) return;
        int inited = 0;
        MPI_Initialized(&inited);
        if (!inited) MPI_Init(nullptr, nullptr);
        active = true;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
    }
    ~MpiSession() {
        int fin = 0;
        if (!active || (MPI_Finalized(&fin), fin)) return;
        MPI_Finalize();
    }
};

struct Case {
    int index = 0, point = 0, repeat = 0;
    std::string name, dir;
    std::vector<std::string> overrides;
};

/// What became of a case. State: 0 finished (values read), 1 failed run, 2 not run (stopped early),
/// 3 finished but a metric could not be read.
struct CaseResult {
    int state = 2;
    int exitCode = 0;
    bool ranNow = false;
    double wall = 0;
    std::vector<double> values;  ///< one per metric, NaN if missing
    std::string message;
};

std::string caseName(int index, int point, int repeat) {
    char b[64];
    std::snprintf(b, sizeof b, "%04d_p%03d_r%d", index, point, repeat);
    return b;
}

std::string valueText(const SweepParameter& p, double v) {
    if (p.integer && v == std::round(v) && std::abs(v) < 9e15) return std::to_string(static_cast<long long>(v));
    return Json(v).dump();
}

/// The number at dotted `path` of a metrics.json; NaN for null (a statistic of no cuttings).
double metricAt(const Json& root, const std::string& path, std::string& error) {
    const Json* cur = &root;
    size_t start = 0;
    std::string walked;
    while (true) {
        const size_t dot = path.find('.', start);
        const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        const Json* next = nullptr;
        if (cur->is_object()) {
            next = findMember(*cur, part);
        } else if (cur->is_array()) {
            char* end = nullptr;
            const unsigned long i = std::strtoul(part.c_str(), &end, 10);
            if (!part.empty() && *end == '\0' && i < cur->size()) next = &cur->at(size_t(i));
        }
        if (!next) {
            std::string keys;
            if (cur->is_object())
                for (const auto& [k, v] : cur->items()) keys += (keys.empty() ? "" : ", ") + k;
            error = "metrics.json has no '" + part + "' at '" + (walked.empty() ? "top level" : walked) + "'" +
                    (keys.empty() ? "" : " (it has: " + keys + ")");
            return kNaN;
        }
        cur = next;
        walked += (walked.empty() ? "" : ".") + part;
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    if (cur->is_null()) return kNaN;
    if (!cur->is_number()) {
        error = "'" + path + "' in metrics.json is not a number";
        return kNaN;
    }
    return cur->get<double>();
}

std::string lastLine(const std::string& path) {
    std::ifstream in(path);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

/// A child `sandbox run`, its stdout and stderr appended to `log`, OMP_NUM_THREADS = threads.
pid_t spawnCase(const std::string& exe, const std::vector<std::string>& args, const std::string& log, bool append,
                int threads) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env.push_back(*e);
    env.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
    std::vector<char*> argv, envp;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    for (const std::string& e : env) envp.push_back(const_cast<char*>(e.c_str()));
    envp.push_back(nullptr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
    if (fd < 0) throw std::runtime_error("cannot open '" + log + "': " + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fd);
        throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    }
    if (pid == 0) {  // child: only async-signal-safe calls until execve
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        const int in = ::open("/dev/null", O_RDONLY);
        if (in >= 0) ::dup2(in, 0);
        ::execve(exe.c_str(), argv.data(), envp.data());
        ::_exit(127);
    }
    ::close(fd);
    return pid;
}

}  // namespace

namespace {
/// The lowest and the highest value of every parameter at once must each give a valid scene: checked
/// before any case runs, so that a bad range fails the sweep at once rather than half its cases.
void validateExtremes(const SweepDef& def) {
    loadScene(def.baseScene, def.sets);
    for (int side = 0; side < 2; ++side) {
        std::vector<std::string> s = def.sets;
        for (const auto& p : def.parameters) {
            double v = side == 0 ? p.lo : p.hi;
            if (!p.levels.empty()) {
                v = p.levels.front();
                for (double l : p.levels) v = side == 0 ? std::min(v, l) : std::max(v, l);
            }
            s.push_back(p.key + "=" + valueText(p, v));
        }
        try {
            loadScene(def.baseScene, s);
        } catch (const InputError& e) {
            throw InputError(def.file + ": the " + (side == 0 ? "lowest" : "highest") +
                             " parameter values give an invalid scene: " + e.what());
        }
    }
}

/// The bed scene of repeats.bed_key (an absolute path); creates OUT/beds.
std::string repeatBedScene(const SweepDef& def, const std::string& outDir) {
    // bed_key = particles.N.file.scene: the bed scene as the base scene resolves it.
    int group = -1;
    if (std::sscanf(def.bedKey.c_str(), "particles.%d.file.scene", &group) != 1 ||
        def.bedKey != "particles." + std::to_string(group) + ".file.scene")
        throw InputError(def.file + " (repeats.bed_key): expected particles.N.file.scene, found '" +
                         def.bedKey + "'");
    const Scene s = loadScene(def.baseScene, def.sets);
    if (group < 0 || size_t(group) >= s.particles.size() || s.particles[size_t(group)].bedScene.empty())
        throw InputError(def.file + " (repeats.bed_key): particle group " + std::to_string(group) +
                         " of the base scene does not load a bed scene");
    const std::string bedScene = fs::absolute(s.particles[size_t(group)].bedScene).lexically_normal().string();
    ensureDirectory(outDir + "/beds");
    return bedScene;
}

/// The override of each repeat ("" without seeds): the seed itself, or with bed_key a bed scene
/// variant per seed, written into OUT/beds.
std::vector<std::string> repeatOverrides(const SweepDef& def, const std::string& outDir) {
    const int R = def.repeats();
    std::vector<std::string> repeatSets(static_cast<size_t>(R));
    if (def.seeds.empty()) return repeatSets;
    const std::string bedScene = def.bedKey.empty() ? std::string() : repeatBedScene(def, outDir);
    for (int r = 0; r < R; ++r) {
        const std::string seed = std::to_string(def.seeds[size_t(r)]);
        if (bedScene.empty()) {
            repeatSets[size_t(r)] = def.seedKey + "=" + seed;
        } else {
            // A variant of the bed scene per seed; the bed cache keys it by its content and names it
            // by the file's stem, so the variant keeps the bed scene's file name (in a folder per seed)
            // and a seed equal to the bed scene's own finds the bed already cached.
            ensureDirectory(outDir + "/beds/seed_" + seed);
            const std::string variant = fs::absolute(outDir + "/beds/seed_" + seed + "/" +
                                                     fs::path(bedScene).filename().string())
                                            .lexically_normal()
                                            .string();
            writeFileAtomic(variant, "# Bed of repeat " + std::to_string(r) + " of " + def.file +
                                         " (written by sandbox sweep)\nextends: " + bedScene + "\nset:\n  " +
                                         def.seedKey + ": " + seed + "\n");
            repeatSets[size_t(r)] = def.bedKey + "=" + variant;
        }
    }
    return repeatSets;
}

/// Every case in sweep order (point-major, then repeat) with its folder and overrides.
std::vector<Case> makeCases(const SweepDef& def, const SweepDesign& design,
                            const std::vector<std::string>& repeatSets, const std::string& outDir) {
    const size_t P = def.parameters.size();
    const int R = def.repeats();
    std::vector<Case> cases;
    for (size_t j = 0; j < design.values.size(); ++j)
        for (int r = 0; r < R; ++r) {
            Case c;
            c.index = int(cases.size());
            c.point = int(j);
            c.repeat = r;
            c.name = caseName(c.index, c.point, r);
            c.dir = outDir + "/cases/" + c.name;
            c.overrides = def.sets;
            for (size_t i = 0; i < P; ++i)
                c.overrides.push_back(def.parameters[i].key + "=" + valueText(def.parameters[i], design.values[j][i]));
            if (!repeatSets[size_t(r)].empty()) c.overrides.push_back(repeatSets[size_t(r)]);
            cases.push_back(c);
        }
    return cases;
}

/// The `sandbox` binary the cases run: --sandbox-exe, else this process's own.
std::string sandboxExecutable(const SweepOptions& opt) {
    std::string exe = opt.sandboxExe;
    if (exe.empty()) {
        char b[4096];
        const ssize_t n = ::readlink("/proc/self/exe", b, sizeof b - 1);
        if (n <= 0) throw std::runtime_error("cannot find the sandbox executable (/proc/self/exe)");
        exe.assign(b, size_t(n));
    }
    return exe;
}

struct Job {
    size_t k;
    bool resume;
};

/// This rank's cases that are not finished yet (marking the finished ones in results), in case order.
/// A case without a folder gets one with its case.json; one whose case.json names other overrides is
/// an error.
std::vector<Job> pendingCases(const SweepDef& def, const std::vector<Case>& cases, const MpiSession& mpi,
                              std::vector<CaseResult>& results) {
    std::vector<Job> todo;
    for (size_t k = 0; k < cases.size(); ++k) {
        if (int(k % size_t(mpi.size)) != mpi.rank) continue;
        const Case& c = cases[k];
        Json caseJson = Json::object();
        caseJson["case"] = c.name;
        caseJson["point"] = int64_t(c.point);
        caseJson["repeat"] = int64_t(c.repeat);
        caseJson["scene"] = def.baseScene;
        caseJson["overrides"] = Json::array();
        for (const auto& o : c.overrides) caseJson["overrides"].push_back(o);
        const std::string cj = c.dir + "/case.json";
        bool finished = false, resume = false;
        if (fs::exists(cj)) {
            const Json old = readJsonFile(cj);
            if (old["overrides"] != caseJson["overrides"])
                throw InputError("'" + c.dir + "' holds a case with other overrides (was the sweep file changed?); "
                                 "use another -o OUT or remove that folder");
            if (fs::exists(c.dir + "/summary.json")) {
                const std::string status = readJsonFile(c.dir + "/summary.json")["status"].get<std::string>();
                finished = status.rfind("complete", 0) == 0 && fs::exists(c.dir + "/metrics.json");
                resume = status == "interrupted";
            }
        } else {
            ensureDirectory(c.dir);
            writeFileAtomic(cj, dumpJson(caseJson) + "\n");
        }
        if (finished) results[k].state = 0;
        else todo.push_back({k, resume});
    }
    return todo;
}

/// " RANK" in the progress lines of a sweep over several ranks, else "".
std::string rankTag(const MpiSession& mpi) { return mpi.size > 1 ? " " + std::to_string(mpi.rank) : ""; }

/// Starts the child `sandbox run` of a job.
pid_t startCase(const SweepOptions& opt, const SweepDef& def, const std::string& exe, const Case& c, const Job& job,
                const MpiSession& mpi) {
    std::vector<std::string> args = {"run", def.baseScene, "-o", c.dir};
    for (const auto& o : c.overrides) { args.push_back("--set"); args.push_back(o); }
    if (job.resume) args.push_back("--resume");
    const pid_t pid = spawnCase(exe, args, c.dir + "/run.log", job.resume, def.caseThreads);
    if (!opt.quiet)
        std::fprintf(stderr, "[sweep%s] start %s%s\n", rankTag(mpi).c_str(), c.name.c_str(),
                     job.resume ? " (resuming)" : "");
    return pid;
}

/// Records how a child ended (its waitpid status) in res.
void recordCaseExit(const Case& c, int status, CaseResult& res) {
    res.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    if (res.exitCode == 0) {
        res.state = 0;
    } else if (gSweepSignal) {
        res.state = 2;  // interrupted: resumes next time
    } else {
        res.state = 1;
        res.message = lastLine(c.dir + "/run.log");
    }
}

/// Runs the pending cases, up to -j children at once (and at most --max-cases started); SIGINT and
/// SIGTERM stop starting new ones and are passed on to the running ones, which save a restart and stop.
/// Returns 130 when interrupted, else 0.
int runCasePool(const SweepOptions& opt, const SweepDef& def, const std::string& exe, const std::vector<Case>& cases,
                const std::vector<Job>& todo, const MpiSession& mpi, std::vector<CaseResult>& results) {
    struct sigaction sa {}, oldInt {}, oldTerm {};
    sa.sa_handler = onSweepSignal;  // no SA_RESTART: waitpid returns EINTR on a signal
    sigemptyset(&sa.sa_mask);
    gSweepSignal = 0;
    sigaction(SIGINT, &sa, &oldInt);
    sigaction(SIGTERM, &sa, &oldTerm);
    std::map<pid_t, std::pair<size_t, std::chrono::steady_clock::time_point>> running;
    size_t next = 0;
    int started = 0, done = 0;
    const size_t owned = todo.size();
    int exitCode = 0;
    while (next < todo.size() || !running.empty()) {
        while (!gSweepSignal && next < todo.size() && int(running.size()) < std::max(opt.jobs, 1) &&
               (opt.maxCases <= 0 || started < opt.maxCases)) {
            const Job& job = todo[next++];
            const pid_t pid = startCase(opt, def, exe, cases[job.k], job, mpi);
            running[pid] = {job.k, std::chrono::steady_clock::now()};
            ++started;
        }
        if (running.empty()) break;  // stopped by maxCases or a signal with nothing left running
        int status = 0;
        const pid_t pid = ::waitpid(-1, &status, 0);
        if (pid < 0) {
            if (errno == EINTR && gSweepSignal) {
                for (const auto& [p, info] : running) ::kill(p, SIGTERM);  // cases save a restart and stop
                continue;
            }
            if (errno == EINTR) continue;
            throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
        }
        auto it = running.find(pid);
        if (it == running.end()) continue;
        const size_t k = it->second.first;
        CaseResult& res = results[k];
        res.ranNow = true;
        res.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
        running.erase(it);
        ++done;
        recordCaseExit(cases[k], status, res);
        if (!opt.quiet)
            std::fprintf(stderr, "[sweep%s] %s %s (%.1f s) [%d/%zu]%s%s\n", rankTag(mpi).c_str(),
                         cases[k].name.c_str(),
                         res.state == 0 ? "done" : res.state == 1 ? "FAILED" : "interrupted", res.wall, done, owned,
                         res.message.empty() ? "" : ": ", res.message.c_str());
    }
    sigaction(SIGINT, &oldInt, nullptr);
    sigaction(SIGTERM, &oldTerm, nullptr);
    if (gSweepSignal) exitCode = 130;
    return exitCode;
}

/// The metric values of this rank's finished cases, from their metrics.json; a metric that cannot be
/// read marks its case state 3.
void readMetricValues(const SweepDef& def, const std::vector<Case>& cases, const MpiSession& mpi,
                      std::vector<CaseResult>& results) {
    for (size_t k = 0; k < cases.size(); ++k) {
        if (int(k % size_t(mpi.size)) != mpi.rank || results[k].state != 0) continue;
        CaseResult& res = results[k];
        const Json mj = readJsonFile(cases[k].dir + "/metrics.json");
        for (const auto& m : def.metrics) {
            std::string error;
            res.values.push_back(metricAt(mj, m.path, error));
            if (!error.empty()) {
                res.state = 3;
                res.message = "metric '" + m.name + "': " + error;
            }
        }
    }
}

/// Gathers every rank's results on rank 0: [index, state, exit code, ran now, wall, values...] per case,
/// and the largest exit code into exitCode on every rank. A single rank has nothing to gather.
void gatherResults(const MpiSession& mpi, size_t M, const std::vector<Case>& cases, std::vector<CaseResult>& results,
                   int& exitCode) {
    const bool root = mpi.rank == 0;
    const size_t rec = 5 + M;
    std::vector<double> mine;
    for (size_t k = 0; k < cases.size(); ++k) {
        if (int(k % size_t(mpi.size)) != mpi.rank) continue;
        const CaseResult& r = results[k];
        mine.insert(mine.end(), {double(k), double(r.state), double(r.exitCode), r.ranNow ? 1.0 : 0.0, r.wall});
        for (size_t m = 0; m < M; ++m) mine.push_back(m < r.values.size() ? r.values[m] : kNaN);
    }
    if (mpi.active && mpi.size > 1) {
        const int n = int(mine.size());
        std::vector<int> counts(static_cast<size_t>(mpi.size)), displs(static_cast<size_t>(mpi.size));
        MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
        std::vector<double> all;
        if (root) {
            int total = 0;
            for (int r = 0; r < mpi.size; ++r) { displs[size_t(r)] = total; total += counts[size_t(r)]; }
            all.resize(size_t(total));
        }
        MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
        int anyStop = exitCode;
        MPI_Allreduce(&exitCode, &anyStop, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
        exitCode = anyStop;
        if (!root) return;
        for (size_t o = 0; o + rec <= all.size(); o += rec) {
            const size_t k = size_t(all[o]);
            CaseResult& r = results[k];
            r.state = int(all[o + 1]);
            r.exitCode = int(all[o + 2]);
            r.ranNow = all[o + 3] != 0;
            r.wall = all[o + 4];
            r.values.assign(all.begin() + long(o + 5), all.begin() + long(o + rec));
            if (r.state == 1 && r.message.empty()) r.message = lastLine(cases[k].dir + "/run.log");
            if (r.state == 3) r.message = "a metric is missing from metrics.json (see run.log)";
        }
    }
}

/// The cases' counts over all ranks.
struct CaseTally {
    int ranNow = 0, failed = 0, notRun = 0;
    double caseWall = 0;
};

CaseTally tallyCases(const std::vector<CaseResult>& results) {
    CaseTally t;
    for (const auto& r : results) {
        t.ranNow += r.ranNow;
        t.caseWall += r.wall;
        t.failed += r.state == 1 || r.state == 3;
        t.notRun += r.state == 2;
    }
    return t;
}

/// OUT/sweep_log.json: the timings, which the analysis files leave out so that they do not depend on them.
void writeSweepLog(const SweepOptions& opt, const SweepDef& def, const MpiSession& mpi, const std::vector<Case>& cases,
                   const std::vector<CaseResult>& results, const CaseTally& tally, double sweepWall) {
    Json log = Json::object();
    log["wall_time_s"] = sweepWall;
    log["case_wall_time_sum_s"] = tally.caseWall;
    log["ranks"] = int64_t(mpi.size);
    log["jobs_per_rank"] = int64_t(opt.jobs);
    log["case_threads"] = int64_t(def.caseThreads);
    log["cases"] = int64_t(cases.size());
    log["ran_now"] = int64_t(tally.ranNow);
    log["failed"] = int64_t(tally.failed);
    log["not_run"] = int64_t(tally.notRun);
    Json per = Json::array();
    for (size_t k = 0; k < cases.size(); ++k)
        if (results[k].ranNow) {
            Json c = Json::object();
            c["case"] = cases[k].name;
            c["wall_time_s"] = results[k].wall;
            c["exit_code"] = int64_t(results[k].exitCode);
            per.push_back(c);
        }
    log["ran"] = per;
    writeFileAtomic(opt.outDir + "/sweep_log.json", dumpJson(log) + "\n");
}

/// The cases as the analysis sees them.
std::vector<SweepCaseOutcome> caseOutcomes(const std::vector<Case>& cases, const std::vector<CaseResult>& results) {
    std::vector<SweepCaseOutcome> outcomes;
    for (size_t k = 0; k < cases.size(); ++k) {
        SweepCaseOutcome o;
        o.name = cases[k].name;
        o.point = cases[k].point;
        o.repeat = cases[k].repeat;
        o.ok = results[k].state == 0;
        o.exitCode = results[k].exitCode;
        o.message = results[k].message;
        o.values = results[k].values;
        outcomes.push_back(o);
    }
    return outcomes;
}

int runSweep(const SweepOptions& opt, const MpiSession& mpi) {
    const auto wall0 = std::chrono::steady_clock::now();
    const bool root = mpi.rank == 0;
    const bool talk = !opt.quiet && root;
    const SweepDef def = loadSweep(opt.sweepPath, opt.overrides);
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();

    const SweepDesign design = makeSweepDesign(def);
    if (root) validateExtremes(def);

    ensureDirectory(opt.outDir);
    ensureDirectory(opt.outDir + "/cases");
    const std::vector<Case> cases = makeCases(def, design, repeatOverrides(def, opt.outDir), opt.outDir);
    if (opt.listOnly) {
        if (root)
            for (const Case& c : cases) {
                std::printf("%s", c.name.c_str());
                for (const auto& o : c.overrides) std::printf(" --set %s", o.c_str());
                std::printf("\n");
            }
        return 0;
    }
    if (talk)
        std::fprintf(stderr, "[sweep] %s: %s, %zu parameters, %zu design points x %d repeats = %zu cases, %d ranks x -j %d\n",
                     def.file.c_str(), methodName(def.method), P, design.values.size(), R, cases.size(), mpi.size, opt.jobs);

    const std::string exe = sandboxExecutable(opt);
    std::vector<CaseResult> results(cases.size());
    const std::vector<Job> todo = pendingCases(def, cases, mpi, results);
    int exitCode = runCasePool(opt, def, exe, cases, todo, mpi, results);
    readMetricValues(def, cases, mpi, results);
    gatherResults(mpi, M, cases, results, exitCode);
    if (!root) return exitCode;

    const CaseTally tally = tallyCases(results);
    const double sweepWall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    writeSweepLog(opt, def, mpi, cases, results, tally, sweepWall);
    if (exitCode == 130 || tally.notRun > 0) {
        if (talk)
            std::fprintf(stderr, "[sweep] %d of %zu cases not run yet (%s); run the same command again to continue\n",
                         tally.notRun, cases.size(), exitCode == 130 ? "interrupted" : "stopped by --max-cases");
        return exitCode == 130 ? 130 : 3;
    }

    const auto order = writeSweepReport(def, design, caseOutcomes(cases, results), opt.outDir);
    if (opt.plots) {
        if (const std::string bad = runPlotScript("plot_sensitivity.py", {opt.outDir}, opt.quiet); !bad.empty())
            std::fprintf(stderr, "[sweep] warning: plotting failed; sensitivity.md and .json are complete. Run: %s\n",
                         bad.c_str());
    }
    if (talk) {
        std::fprintf(stderr, "[sweep] %zu cases (%d run now, %d failed) in %.1f s; ranking:", cases.size(),
                     tally.ranNow, tally.failed, sweepWall);
        for (const auto& [name, score] : order) std::fprintf(stderr, " %s %.2f", name.c_str(), score);
        std::fprintf(stderr, "\n[sweep] report: %s/sensitivity.md\n", opt.outDir.c_str());
    }
    return 0;
}
}  // namespace

int sweepCommand(const SweepOptions& opt) {
    MpiSession mpi;
    try {
        return runSweep(opt, mpi);
    } catch (const std::exception& e) {
        // An error on one rank (a bad sweep file, an unreadable case) must not leave the other ranks
        // waiting in the gather forever: print it here and abort the whole job.
        if (mpi.active && mpi.size > 1) {
            std::fprintf(stderr, "error (rank %d): %s\n", mpi.rank, e.what());
            std::fflush(stderr);
            MPI_Abort(MPI_COMM_WORLD, 2);
        }
        throw;
    }
}

}  // namespace rasp
