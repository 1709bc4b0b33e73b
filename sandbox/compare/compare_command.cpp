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

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "sandbox/output/plot_script.h"
#include "sandbox/run/run_command.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {
namespace fs = std::filesystem;

struct Design {
    std::string label, dir;
    bool results = false;  ///< given as a results folder (a run's or `sandbox track`'s): not run here
    std::vector<double> speed, elevation, azimuth, mass, inCup;
    bool fatesKnown = true;  ///< false for footage (fate "unknown"): no capture from it
    Json metrics;
};

/// Finite values only: footage cannot observe every angle (NaN in metrics.csv), and such a metric is
/// then compared over the cuttings that have it, or reported n/a.
std::vector<double> finite(const std::vector<double>& v) {
    std::vector<double> out;
    for (double x : v)
        if (std::isfinite(x)) out.push_back(x);
    return out;
}

/// metrics.json member `key` of `j`, or a null Json if absent (tracker results have no loads or capture).
const Json& member(const Json& j, const char* key) {
    static const Json kNull;
    return j.is_object() && j.contains(key) ? j[key] : kNull;
}

/// metrics.csv of a run: the columns the comparison needs.
void readCuttings(Design& d) {
    const std::string path = d.dir + "/metrics.csv";
    std::ifstream in(path);
    if (!in) throw InputError("cannot read '" + path + "' (did the scene have a metrics block?)");
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    {
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) header.push_back(c);
    }
    auto column = [&](const std::string& name) {
        for (size_t k = 0; k < header.size(); ++k)
            if (header[k] == name) return k;
        throw InputError(path + ":1: missing column '" + name + "'");
    };
    const size_t cs = column("speed"), ce = column("elevation_deg"), ca = column("azimuth_deg"), cm = column("mass"),
                 cf = column("fate");
    int lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        if (cells.size() != header.size())
            throw InputError(path + ":" + std::to_string(lineNo) + ": expected " + std::to_string(header.size()) +
                             " columns, found " + std::to_string(cells.size()));
        d.speed.push_back(std::stod(cells[cs]));
        d.elevation.push_back(std::stod(cells[ce]));
        d.azimuth.push_back(std::stod(cells[ca]));
        d.mass.push_back(std::stod(cells[cm]));
        d.inCup.push_back(cells[cf] == "cup" ? 1.0 : 0.0);
        if (cells[cf] == "unknown") d.fatesKnown = false;
    }
    if (!d.fatesKnown) d.inCup.clear();
}

std::string fmt(double v, int prec = 4) {
    if (!std::isfinite(v)) return "n/a";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    return b;
}
std::string fmtCi(const Interval& ci) { return "[" + fmt(ci.lo) + ", " + fmt(ci.hi) + "]"; }
bool excludesZero(const Interval& ci) { return std::isfinite(ci.lo) && (ci.lo > 0 || ci.hi < 0); }

Statistic medianStat() {
    return [](const std::vector<double>& v) { return percentile(v, 50.0); };
}

Json ciJson(const Interval& ci) { return Json::array({ci.lo, ci.hi}); }


/// The designs of the command line, in order: scene files (validated before any run starts) or the
/// folders of finished runs / `sandbox track` footage. Labels are made unique.
std::vector<Design> collectDesigns(const CompareOptions& opt) {
    std::vector<Design> designs;
    for (const std::string& scenePath : opt.scenes) {
        Design d;
        if (fs::is_directory(scenePath)) {
            // A results folder: a finished run, or `sandbox track` footage (same metrics schema).
            if (!fs::is_regular_file(scenePath + "/metrics.json") || !fs::is_regular_file(scenePath + "/metrics.csv"))
                throw InputError("'" + scenePath + "' is a folder without metrics.json and metrics.csv: compare takes "
                                 "scene files, or the output folders of runs with a metrics block or of sandbox track");
            d.results = true;
            d.dir = scenePath;
            d.label = fs::path(scenePath).lexically_normal().filename().string();
            if (d.label.empty() || d.label == ".") d.label = fs::path(scenePath).lexically_normal().parent_path().filename().string();
        } else {
            const Scene scene = loadScene(scenePath, opt.overrides);  // validates before any run starts
            if (!scene.metrics.enabled)
                throw InputError(scenePath + ": compare needs a 'metrics' block (the flow metrics it compares)");
            d.label = scene.name;
        }
        for (const Design& other : designs)
            if (other.label == d.label) d.label += "_" + std::to_string(designs.size() + 1);
        if (!d.results) d.dir = opt.outDir + "/" + d.label;
        designs.push_back(d);
    }
    return designs;
}

/// Runs the designs that are scenes (unless --reuse finds their metrics) and reads every design's
/// cuttings and metrics. Returns 0, or the exit code of the run that did not complete.
int runDesigns(const CompareOptions& opt, std::vector<Design>& designs) {
    for (size_t k = 0; k < designs.size(); ++k) {
        Design& d = designs[k];
        const bool done = d.results || (opt.reuse && fs::exists(d.dir + "/metrics.json"));
        if (!done) {
            if (!opt.quiet)
                std::fprintf(stderr, "[compare] design %zu/%zu: %s -> %s\n", k + 1, designs.size(),
                             opt.scenes[k].c_str(), d.dir.c_str());
            RunOptions o;
            o.scenePath = opt.scenes[k];
            o.outDir = d.dir;
            o.overrides = opt.overrides;
            o.quiet = opt.quiet;
            const int rc = runScene(o);
            if (rc != 0) {
                std::fprintf(stderr, "[compare] design '%s' did not complete (exit %d); re-run the same command "
                                     "with --reuse to keep the designs already done\n", d.label.c_str(), rc);
                return rc;
            }
        }
        readCuttings(d);
        d.metrics = readJsonFile(d.dir + "/metrics.json");
        d.speed = finite(d.speed);
        d.elevation = finite(d.elevation);
        d.azimuth = finite(d.azimuth);
    }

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

/// The report being written: compare.json and compare.md side by side.
struct CompareReport {
    Json json;
    std::ostringstream md;
    int resamples = 0;
    double confidence = 0.95;
    uint64_t seed = 20261212;  ///< bootstrap seeds are seed + an offset per table and design
};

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
    ensureDirectory(opt.outDir);
    std::vector<Design> designs = collectDesigns(opt);
    if (const int rc = runDesigns(opt, designs); rc != 0) return rc;
    const double centre = unwrapAzimuths(designs);
    CompareReport rep;
    rep.resamples = opt.resamples;
    rep.json = Json::object();
    writeDesignsTable(designs, centre, rep);
    writeMetricTables(designs, rep);
    writeCaptureTable(designs, rep);
    writeLoadTables(designs, rep);
    const Json& report = rep.json;
    const std::ostringstream& md = rep.md;
    writeFileAtomic(opt.outDir + "/compare.json", dumpJson(report) + "\n");
    writeFileAtomic(opt.outDir + "/compare.md", md.str());

    std::vector<std::string> args = {opt.outDir};
    for (const Design& d : designs) {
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
