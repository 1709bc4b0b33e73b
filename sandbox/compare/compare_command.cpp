// `sandbox compare A.yaml B.yaml [...] -o OUT`: runs two or more designs and reports their differences.
//
// Each scene runs into OUT/<scene name>/ (a bed scene they share is made once and cached, so all designs
// are cut from the same bed). The report compares every design with the first (the baseline):
//  - per metric (speed, elevation, azimuth): n, mean, median, std, p5/p95, and the deltas of mean and
//    median with 95 % percentile-bootstrap confidence intervals over cuttings (Efron & Tibshirani 1993,
//    ch. 13; resampling each design's cuttings independently). A delta whose interval excludes 0 is
//    marked as a difference the run can resolve.
//  - capture fraction by count (bootstrap of the 0/1 "in cup" indicator) and by mass;
//  - loads: mean torque about the spin axis, drive power, peak force of each cutter and the mean arm force
//    (time series, reported without an interval: consecutive samples are correlated, so an i.i.d.
//    bootstrap would overstate the precision).
// Azimuths of all designs are unwrapped about the baseline's circular mean before any statistic.
#include "sandbox/compare/compare_command.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <atomic>
#include <thread>

#include "sandbox/compare/bed_spread.h"
#include "sandbox/compare/compare_design.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "sandbox/core/subprocess.h"
#include "sandbox/output/plot_script.h"
#include "sandbox/run/run_command.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {
namespace fs = std::filesystem;
using compare::CompareReport;
using compare::Design;
using compare::ciJson;
using compare::excludesZero;
using compare::fmt;
using compare::fmtCi;
using compare::medianStat;
using compare::member;

/// The designs of the command line, in order: scene files (validated before any run starts) or the
/// folders of finished runs / `sandbox track` footage. Labels are made unique. bedGroups[d]: the particle
/// groups of design d that load a bed scene (what --beds re-seeds).
std::vector<Design> collectDesigns(const CompareOptions& opt, std::vector<std::vector<int>>& bedGroups) {
    std::vector<Design> designs;
    for (const std::string& scenePath : opt.scenes) {
        Design d;
        std::vector<int> groups;
        if (fs::is_directory(scenePath)) {
            // A results folder: a finished run, or `sandbox track` footage (same metrics schema).
            if (!fs::is_regular_file(scenePath + "/metrics.json") || !fs::is_regular_file(scenePath + "/metrics.csv"))
                throw InputError("'" + scenePath + "' is a folder without metrics.json and metrics.csv: compare takes "
                                 "scene files, or the output folders of runs with a metrics block or of sandbox track");
            if (opt.beds > 1)
                throw InputError("--beds " + std::to_string(opt.beds) + " runs every design on " + std::to_string(opt.beds) +
                                 " beds, but '" + scenePath + "' is a results folder (one finished run): pass scene files");
            d.results = true;
            d.dir = scenePath;
            d.label = fs::path(scenePath).lexically_normal().filename().string();
            if (d.label.empty() || d.label == ".") d.label = fs::path(scenePath).lexically_normal().parent_path().filename().string();
        } else {
            const Scene scene = loadScene(scenePath, opt.overrides);  // validates before any run starts
            if (!scene.metrics.enabled)
                throw InputError(scenePath + ": compare needs a 'metrics' block (the flow metrics it compares)");
            d.label = scene.name;
            for (size_t g = 0; g < scene.particles.size(); ++g)
                if (!scene.particles[g].bedScene.empty()) groups.push_back(int(g));
            if (opt.beds > 1 && groups.empty())
                throw InputError("--beds " + std::to_string(opt.beds) + ": " + scenePath +
                                 " loads no bed scene (a particle group 'file: {scene: BED.yaml}'), so it has no other "
                                 "bed realisation to run on; use --beds 1");
        }
        for (const Design& other : designs)
            if (other.label == d.label) d.label += "_" + std::to_string(designs.size() + 1);
        if (!d.results) d.dir = opt.outDir + "/" + d.label;
        designs.push_back(d);
        bedGroups.push_back(groups);
    }
    return designs;
}

/// One run of a design on one bed realisation.
struct PlannedRun {
    size_t design;
    int bed;
    std::string dir;
    std::vector<std::string> overrides;
};

/// Every run the comparison needs, design-major (with -j, the first runs of the baseline make different
/// beds at once). --reuse skips runs whose metrics.json exists.
std::vector<PlannedRun> planRuns(const CompareOptions& opt, std::vector<std::vector<Design>>& beds,
                                 const std::vector<std::vector<int>>& bedGroups) {
    std::vector<PlannedRun> runs;
    for (size_t d = 0; d < beds.size(); ++d)
        for (int k = 0; k < int(beds[d].size()); ++k) {
            Design& run = beds[d][size_t(k)];
            if (run.results) continue;
            if (opt.beds > 1) run.dir = opt.outDir + "/" + run.label + "/bed_" + std::to_string(k);
            if (opt.reuse && fs::exists(run.dir + "/metrics.json")) continue;
            PlannedRun r{d, k, run.dir, opt.overrides};
            if (opt.beds > 1)
                for (int g : bedGroups[d]) r.overrides.push_back("particles." + std::to_string(g) + ".file.realisation=" + std::to_string(k));
            runs.push_back(r);
        }
    return runs;
}

/// The `sandbox` binary child runs start: --sandbox-exe, else this process's own.
std::string sandboxExecutable(const CompareOptions& opt) {
    if (!opt.sandboxExe.empty()) return opt.sandboxExe;
    char b[4096];
    const ssize_t n = ::readlink("/proc/self/exe", b, sizeof b - 1);
    if (n <= 0) throw InputError("cannot find the sandbox executable (/proc/self/exe) for --jobs");
    return std::string(b, size_t(n));
}

/// Runs the planned runs: in this process one after the other (--jobs 1), or as --jobs child processes
/// with threads/jobs OpenMP threads each. Returns 0, or the exit code of the first run that failed.
int executeRuns(const CompareOptions& opt, const std::vector<PlannedRun>& runs) {
    auto say = [&](size_t i, const PlannedRun& r) {
        if (!opt.quiet)
            std::fprintf(stderr, "[compare] run %zu/%zu: %s%s -> %s\n", i + 1, runs.size(), opt.scenes[r.design].c_str(),
                         opt.beds > 1 ? (" on bed " + std::to_string(r.bed)).c_str() : "", r.dir.c_str());
    };
    auto failed = [&](const PlannedRun& r, int rc) {
        std::fprintf(stderr, "[compare] %s did not complete (exit %d); re-run the same command with --reuse to keep "
                             "the runs already done\n", r.dir.c_str(), rc);
        return rc;
    };
    if (opt.jobs <= 1) {
        for (size_t i = 0; i < runs.size(); ++i) {
            say(i, runs[i]);
            RunOptions o;
            o.scenePath = opt.scenes[runs[i].design];
            o.outDir = runs[i].dir;
            o.overrides = runs[i].overrides;
            o.quiet = opt.quiet;
            if (const int rc = runScene(o); rc != 0) return failed(runs[i], rc);
        }
        return 0;
    }
    const std::string exe = sandboxExecutable(opt);
    const int threads = std::max(1, int(std::thread::hardware_concurrency()) / opt.jobs);
    std::vector<int> codes(runs.size(), 0);
    std::atomic<size_t> next{0};
    std::vector<std::thread> workers;
    for (int w = 0; w < std::min<int>(opt.jobs, int(runs.size())); ++w)
        workers.emplace_back([&] {
            for (size_t i; (i = next++) < runs.size();) {
                say(i, runs[i]);
                std::vector<std::string> argv = {exe, "run", opt.scenes[runs[i].design], "-o", runs[i].dir, "--quiet",
                                                 "--set", "threads=" + std::to_string(threads)};
                for (const std::string& o : runs[i].overrides) argv.insert(argv.end(), {"--set", o});
                const ExitStatus st = runProgram(argv, ChildStdout::Discard);
                codes[i] = st.ok() ? 0 : st.code > 0 ? st.code : 1;
                if (!st.ok()) std::fprintf(stderr, "[compare] %s\n", describeExit(commandLine(argv), st).c_str());
            }
        });
    for (std::thread& t : workers) t.join();
    for (size_t i = 0; i < runs.size(); ++i)
        if (codes[i] != 0) return failed(runs[i], codes[i]);
    return 0;
}

/// Runs what is missing and reads every run back. beds[d][k]: design d on bed k (k = 0 only without
/// --beds; then beds[d][0] is the design itself).
int runDesigns(const CompareOptions& opt, const std::vector<Design>& designs,
               const std::vector<std::vector<int>>& bedGroups, std::vector<std::vector<Design>>& beds) {
    beds.assign(designs.size(), {});
    for (size_t d = 0; d < designs.size(); ++d) beds[d].assign(size_t(std::max(opt.beds, 1)), designs[d]);
    if (const int rc = executeRuns(opt, planRuns(opt, beds, bedGroups)); rc != 0) return rc;
    for (auto& runs : beds)
        for (Design& run : runs) compare::readDesign(run);
    return 0;
}

/// Unwraps every design's azimuths about the circular mean of the first design that observed any;
/// returns that centre [deg].
double unwrapAzimuths(std::vector<Design>& designs) {
    std::vector<double> allAzimuths;
    for (const Design& d : designs)
        if (allAzimuths.empty()) allAzimuths = d.azimuth;  // the first design that observed azimuths
    const double centre = allAzimuths.empty() ? 0.0 : summarizeAzimuth(allAzimuths).unwrapCentre;
    for (Design& d : designs) d.azimuth = unwrapAboutDeg(d.azimuth, centre);

    return centre;
}

void writeDesignsTable(const std::vector<Design>& designs, double centre, CompareReport& rep) {
    const int B = rep.resamples;
    const double conf = rep.confidence;
    Json& report = rep.json;
    std::ostringstream& md = rep.md;
    report["baseline"] = designs[0].label;
    report["confidence"] = conf;
    report["resamples"] = int64_t(B);
    report["azimuth_unwrap_centre"] = centre;
    report["designs"] = Json::array();

    md << "# Design comparison\n\n";
    md << "Baseline: **" << designs[0].label << "**. Deltas are design minus baseline with 95 % percentile-bootstrap "
          "confidence intervals over cuttings (" << B << " resamples); **bold** deltas have an interval that "
          "excludes zero. Azimuths are unwrapped about the baseline's circular mean (" << fmt(centre) << " deg).\n\n";
    md << "| design | run directory | cuttings | cuttings mass [mg] |\n|---|---|---|---|\n";
    for (const Design& d : designs) {
        const Json& mass = member(member(d.metrics, "cuttings"), "mass");
        md << "| " << d.label << " | `" << d.dir << "` | " << d.speed.size() << " | "
           << (mass.is_number() ? fmt(1e6 * mass.get<double>()) : "n/a") << " |\n";
    }
    md << "\n";

}

/// Speed, elevation and azimuth: per-design summaries and bootstrap deltas against the baseline.
void writeMetricTables(const std::vector<Design>& designs, CompareReport& rep) {
    const int B = rep.resamples;
    const double conf = rep.confidence;
    const uint64_t seed = rep.seed;
    Json& report = rep.json;
    std::ostringstream& md = rep.md;
    struct MetricRef {
        const char* key;
        const char* title;
        const char* unit;
        std::vector<double> Design::*values;
    };
    const MetricRef metricsList[] = {{"speed", "Velocity magnitude", "m/s", &Design::speed},
                                     {"elevation", "Elevation angle", "deg", &Design::elevation},
                                     {"azimuth", "Azimuth angle", "deg", &Design::azimuth}};
    for (size_t k = 0; k < designs.size(); ++k) {
        Json dj = Json::object();
        dj["label"] = designs[k].label;
        dj["dir"] = designs[k].dir;
        dj["cuttings"] = int64_t(designs[k].speed.size());
        report["designs"].push_back(dj);
    }
    for (const MetricRef& m : metricsList) {
        md << "## " << m.title << " [" << m.unit << "]\n\n";
        md << "| design | n | mean | median | std | p5 | p95 | Δ mean (95 % CI) | Δ median (95 % CI) |\n"
              "|---|---|---|---|---|---|---|---|---|\n";
        const std::vector<double>& base = designs[0].*m.values;
        for (size_t k = 0; k < designs.size(); ++k) {
            const std::vector<double>& v = designs[k].*m.values;
            const Summary s = summarize(v);
            Json mj = Json::object();
            mj["n"] = int64_t(s.n);
            mj["mean"] = s.mean;
            mj["median"] = s.p50;
            mj["std"] = s.std;
            mj["p5"] = s.p5;
            mj["p95"] = s.p95;
            std::string dMean = "—", dMedian = "—";
            if (k > 0 && !v.empty() && !base.empty()) {
                const Interval ciMean = bootstrapDifferenceCI(base, v, sampleMean, B, conf, seed + k);
                const Interval ciMedian = bootstrapDifferenceCI(base, v, medianStat(), B, conf, seed + 100 + k);
                const double dm = s.mean - sampleMean(base), dmed = s.p50 - percentile(base, 50);
                mj["delta_mean"] = dm;
                mj["delta_mean_ci"] = ciJson(ciMean);
                mj["delta_median"] = dmed;
                mj["delta_median_ci"] = ciJson(ciMedian);
                dMean = (excludesZero(ciMean) ? "**" + fmt(dm) + "**" : fmt(dm)) + " " + fmtCi(ciMean);
                dMedian = (excludesZero(ciMedian) ? "**" + fmt(dmed) + "**" : fmt(dmed)) + " " + fmtCi(ciMedian);
            } else if (k > 0) {
                dMean = dMedian = designs[k].speed.empty() || designs[0].speed.empty() ? "n/a (no cuttings)"
                                                                                         : "n/a (not observed)";
            }
            report["designs"][k][m.key] = mj;
            md << "| " << designs[k].label << " | " << s.n << " | " << fmt(s.mean) << " | " << fmt(s.p50) << " | "
               << fmt(s.std) << " | " << fmt(s.p5) << " | " << fmt(s.p95) << " | " << dMean << " | " << dMedian << " |\n";
        }
        md << "\n";
    }

}

/// Capture fractions with bootstrap intervals (runs only: footage does not see where cuttings went).
void writeCaptureTable(const std::vector<Design>& designs, CompareReport& rep) {
    const int B = rep.resamples;
    const double conf = rep.confidence;
    const uint64_t seed = rep.seed;
    Json& report = rep.json;
    std::ostringstream& md = rep.md;
    md << "## Capture in the cup\n\n| design | in cup / cuttings | by count (95 % CI) | by mass | entered the cup | Δ by count (95 % CI) |\n"
          "|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < designs.size(); ++k) {
        const Design& d = designs[k];
        const Json& cap = member(d.metrics, "capture");
        if (!cap.is_object() || !d.fatesKnown) {  // footage: where the cuttings went is not observed
            report["designs"][k]["capture"] = Json(nullptr);
            md << "| " << d.label << " | n/a | n/a (not observed) | n/a | n/a | — |\n";
            continue;
        }
        Json cj = Json::object();
        std::string byCount = "n/a", delta = "—";
        if (!d.inCup.empty() && !cap["count_fraction"].is_null()) {
            const Interval ci = bootstrapCI(d.inCup, sampleMean, B, conf, seed + 200 + k);
            cj["count_fraction"] = sampleMean(d.inCup);
            cj["count_fraction_ci"] = ciJson(ci);
            byCount = fmt(100 * sampleMean(d.inCup), 3) + " % [" + fmt(100 * ci.lo, 3) + ", " + fmt(100 * ci.hi, 3) + "]";
            if (k > 0 && !designs[0].inCup.empty() && designs[0].fatesKnown) {
                const Interval cd = bootstrapDifferenceCI(designs[0].inCup, d.inCup, sampleMean, B, conf, seed + 300 + k);
                const double dd = sampleMean(d.inCup) - sampleMean(designs[0].inCup);
                cj["delta_count_fraction"] = dd;
                cj["delta_count_fraction_ci"] = ciJson(cd);
                const std::string txt = fmt(100 * dd, 3) + " pp [" + fmt(100 * cd.lo, 3) + ", " + fmt(100 * cd.hi, 3) + "]";
                delta = excludesZero(cd) ? "**" + txt + "**" : txt;
            }
        }
        cj["mass_fraction"] = cap["mass_fraction"];
        report["designs"][k]["capture"] = cj;
        md << "| " << d.label << " | " << cap["in_cup"].get<int64_t>() << " / " << d.inCup.size() << " | " << byCount << " | "
           << (cap["mass_fraction"].is_null() ? "n/a" : fmt(100 * cap["mass_fraction"].get<double>(), 3) + " %") << " | "
           << cap["entered_cup"].get<int64_t>() << " | " << delta << " |\n";
    }
}

/// Tool and arm loads (time series: no bootstrap intervals).
void writeLoadTables(const std::vector<Design>& designs, CompareReport& rep) {
    Json& report = rep.json;
    std::ostringstream& md = rep.md;
    md << "\n## Loads (mean over the measurement window)\n\n"
          "| design | tool | axis torque [mN·m] | drive power [W] | mean force [N] | peak force [N] |\n|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < designs.size(); ++k) {
        const Json& loads = member(designs[k].metrics, "loads");
        if (!member(loads, "tools").is_object()) continue;  // footage has no loads
        Json lj = Json::object();
        for (const auto& [tool, tj] : loads["tools"].items()) {
            if (!tj.contains("axis_torque_mean")) continue;
            const Json& f = tj["mean_force"];
            const double fm = std::sqrt(f[0].get<double>() * f[0].get<double>() + f[1].get<double>() * f[1].get<double>() +
                                        f[2].get<double>() * f[2].get<double>());
            md << "| " << designs[k].label << " | " << tool << " | " << fmt(1e3 * tj["axis_torque_mean"].get<double>())
               << " | " << fmt(tj["drive_power_mean"].get<double>()) << " | " << fmt(fm) << " | "
               << fmt(tj["peak_force"].get<double>()) << " |\n";
            lj[tool] = tj;
        }
        lj["arm_mean_force"] = loads["arm_mean_force"];
        report["designs"][k]["loads"] = lj;
    }
    const Json& armTools = member(member(designs[0].metrics, "loads"), "arm_tools");
    md << "\nArm: mean force of the tools " ;
    if (armTools.is_array())
        for (const auto& t : armTools) md << "`" << t.get<std::string>() << "` ";
    md << "on the lander arm [N]:\n\n| design | Fx | Fy | Fz |\n|---|---|---|---|\n";
    for (const Design& d : designs) {
        const Json& a = member(member(d.metrics, "loads"), "arm_mean_force");
        if (!a.is_array()) continue;
        md << "| " << d.label << " | " << fmt(a[0].get<double>()) << " | " << fmt(a[1].get<double>()) << " | "
           << fmt(a[2].get<double>()) << " |\n";
    }
    md << "\nLoads are time series (consecutive samples are correlated), so they carry no bootstrap interval.\n\n";
    md << "Plots: `compare_speed.png`, `compare_elevation.png`, `compare_azimuth.png`, `compare_capture.png`.\n";

}

}  // namespace

int compareCommand(const CompareOptions& opt) {
    if (opt.scenes.size() < 2) throw InputError("compare needs at least two scene files");
    if (opt.beds < 1) throw InputError("--beds: expected a number of beds >= 1, found " + std::to_string(opt.beds));
    if (opt.beds == 2)
        throw InputError("--beds 2: an interval over beds needs at least 3 of them (with 2 the Student-t factor is "
                         "12.7 and the interval says nothing); use --beds 1 or --beds 3 or more");
    ensureDirectory(opt.outDir);
    std::vector<std::vector<int>> bedGroups;
    const std::vector<Design> designs = collectDesigns(opt, bedGroups);
    std::vector<std::vector<Design>> beds;
    if (const int rc = runDesigns(opt, designs, bedGroups, beds); rc != 0) return rc;
    // Azimuths of every run unwrapped about one centre (the baseline's first run).
    std::vector<Design*> all;
    for (auto& runs : beds)
        for (Design& run : runs) all.push_back(&run);
    std::vector<Design> firsts;
    for (auto& runs : beds) firsts.push_back(runs[0]);
    const double centre = unwrapAzimuths(firsts);
    for (Design* run : all) run->azimuth = unwrapAboutDeg(run->azimuth, centre);
    for (size_t d = 0; d < beds.size(); ++d) firsts[d] = beds[d][0];
    CompareReport rep;
    rep.resamples = opt.resamples;
    rep.json = Json::object();
    writeDesignsTable(firsts, centre, rep);
    if (opt.beds > 1) {
        compare::writeBedSpreadTables(beds, rep);
        rep.md << "## Bed 0 alone\n\nThe tables below are the comparison on bed 0 only, with bootstrap intervals over its "
                  "cuttings (what `compare` without --beds reports); they do not hold the spread between beds.\n\n";
    }
    writeMetricTables(firsts, rep);
    writeCaptureTable(firsts, rep);
    writeLoadTables(firsts, rep);
    const Json& report = rep.json;
    const std::ostringstream& md = rep.md;
    writeFileAtomic(opt.outDir + "/compare.json", dumpJson(report) + "\n");
    writeFileAtomic(opt.outDir + "/compare.md", md.str());

    std::vector<std::string> args = {opt.outDir};
    for (const Design& d : firsts) {
        args.push_back(d.label);
        args.push_back(d.dir);
    }
    if (const std::string failed = runPlotScript("plot_compare.py", args, opt.quiet); !failed.empty())
        std::fprintf(stderr, "[compare] warning: plotting failed; compare.md and compare.json are complete. Run: %s\n",
                     failed.c_str());
    if (!opt.quiet) std::fprintf(stderr, "[compare] report: %s/compare.md\n", opt.outDir.c_str());
    return 0;
}

}  // namespace rasp
