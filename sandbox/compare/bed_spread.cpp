#include "sandbox/compare/bed_spread.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace rasp::compare {

namespace {

double kNaNValue() { return std::numeric_limits<double>::quiet_NaN(); }

/// One number per run, and (for statistics of the cuttings) its bootstrap standard error in that run.
struct Quantity {
    std::string key, title;
    double scale;  ///< report unit per SI unit (100 for a fraction in %, 1e3 for mN·m)
    std::function<double(const Design&)> value;
    std::vector<double> Design::*sample = nullptr;  ///< the cuttings it is a statistic of, if any
    Statistic statistic;
};

std::vector<Quantity> quantities(const std::vector<std::vector<Design>>& beds) {
    std::vector<Quantity> q;
    auto ofSample = [&](const std::string& key, const std::string& title, std::vector<double> Design::*s,
                        const Statistic& stat) {
        q.push_back({key, title, 1.0, [s, stat](const Design& d) { return (d.*s).empty() ? kNaNValue() : stat(d.*s); }, s, stat});
    };
    q.push_back({"cuttings", "cuttings", 1.0, [](const Design& d) { return double(d.speed.size()); }});
    const struct { const char* key; const char* title; std::vector<double> Design::*s; } samples[] = {
        {"speed", "speed [m/s]", &Design::speed},
        {"elevation", "elevation [deg]", &Design::elevation},
        {"azimuth", "azimuth (unwrapped) [deg]", &Design::azimuth}};
    for (const auto& m : samples) {
        ofSample(std::string(m.key) + "_mean", std::string(m.title) + " mean", m.s, sampleMean);
        ofSample(std::string(m.key) + "_p5", std::string(m.title) + " p5", m.s, [](const std::vector<double>& v) { return percentile(v, 5); });
        ofSample(std::string(m.key) + "_median", std::string(m.title) + " median", m.s, medianStat());
        ofSample(std::string(m.key) + "_p95", std::string(m.title) + " p95", m.s, [](const std::vector<double>& v) { return percentile(v, 95); });
    }
    q.push_back({"capture_count_fraction", "capture by count [%]", 100.0,
                 [](const Design& d) { return d.inCup.empty() ? kNaNValue() : sampleMean(d.inCup); }, &Design::inCup,
                 sampleMean});
    // Mean torque about the spin axis of each rotating tool of the baseline's first run.
    const Json& tools = member(member(beds[0][0].metrics, "loads"), "tools");
    if (tools.is_object())
        for (const auto& [tool, tj] : tools.items()) {
            if (!tj.contains("axis_torque_mean")) continue;
            const std::string name = tool;
            q.push_back({"torque_" + name, name + " axis torque [mN·m]", 1e3, [name](const Design& d) {
                             const Json& t = member(member(member(d.metrics, "loads"), "tools"), name.c_str());
                             return t.is_object() && t.contains("axis_torque_mean") ? t["axis_torque_mean"].get<double>()
                                                                                    : kNaNValue();
                         }});
        }
    return q;
}

struct Spread {
    double mean = kNaNValue(), sd = kNaNValue();
};
Spread spreadOf(const std::vector<double>& v) {
    Spread s;
    std::vector<double> f;
    for (double x : v)
        if (std::isfinite(x)) f.push_back(x);
    if (f.empty()) return s;
    s.mean = sampleMean(f);
    s.sd = f.size() > 1 ? sampleStd(f) : kNaNValue();
    return s;
}

}  // namespace

void writeBedSpreadTables(const std::vector<std::vector<Design>>& beds, CompareReport& rep) {
    const size_t nBeds = beds[0].size();
    const double conf = rep.confidence;
    const double t = studentTQuantile(0.5 + conf / 2, double(nBeds - 1));
    const double z = 1.959963984540054;  // two-sided 95 % normal quantile: bootstrap interval → standard error
    std::ostringstream& md = rep.md;
    Json& out = rep.json["beds"];
    out = Json::object();
    out["count"] = int64_t(nBeds);
    out["interval"] = "Student t over the paired per-bed differences, " + std::to_string(nBeds - 1) + " degrees of freedom";
    out["bed_spread_dominates_ratio"] = kBedSpreadDominates;
    out["quantities"] = Json::object();

    md << "## Across " << nBeds << " beds\n\n"
       << "Every design ran on the same " << nBeds << " beds (realisation 0 is the scene's own bed; realisation k "
          "re-seeds its fill with seed + k). Δ is the mean over beds of (design − baseline on the same bed), with a "
       << int(100 * conf + 0.5) << " % Student-t interval over the " << nBeds << " paired differences (t = " << fmt(t)
       << "): it holds the bed-to-bed spread and each run's own sampling noise. **Bold**: the interval excludes 0. "
          "*bed/run* is the baseline's standard deviation between beds over one run's bootstrap standard error; above "
       << kBedSpreadDominates << " the spread between beds dominates, and a comparison on one bed would understate "
          "the uncertainty.\n\n";
    int dominated = 0, withSe = 0;
    for (const Quantity& q : quantities(beds)) {
        Json qj = Json::object();
        qj["title"] = q.title;
        qj["scale"] = q.scale;
        qj["designs"] = Json::array();
        std::vector<std::vector<double>> v(beds.size());
        for (size_t d = 0; d < beds.size(); ++d) {
            for (const Design& run : beds[d]) v[d].push_back(q.value(run));
            const Spread s = spreadOf(v[d]);
            qj["designs"].push_back({{"label", beds[d][0].label}, {"per_bed", v[d]}, {"mean", s.mean}, {"sd_between_beds", s.sd}});
        }
        // One run's own precision: the bootstrap standard error of the statistic over its cuttings.
        double ratio = kNaNValue();
        if (q.sample) {
            std::vector<double> se;
            for (size_t k = 0; k < nBeds; ++k) {
                const std::vector<double>& x = beds[0][k].*q.sample;
                if (x.size() < 2) continue;
                const Interval ci = bootstrapCI(x, q.statistic, rep.resamples, conf, rep.seed + 500 + k);
                se.push_back((ci.hi - ci.lo) / (2 * z));
            }
            const Spread base = spreadOf(v[0]);
            if (!se.empty() && sampleMean(se) > 0) ratio = base.sd / sampleMean(se);
            qj["run_bootstrap_se"] = se.empty() ? Json(nullptr) : Json(sampleMean(se));
        }
        qj["bed_sd_over_run_se"] = std::isfinite(ratio) ? Json(ratio) : Json(nullptr);
        const bool dominates = std::isfinite(ratio) && ratio > kBedSpreadDominates;
        qj["bed_spread_dominates"] = dominates;
        if (std::isfinite(ratio)) {
            ++withSe;
            dominated += dominates;
        }
        qj["deltas"] = Json::array();
        for (size_t d = 1; d < beds.size(); ++d) {
            std::vector<double> diff;
            for (size_t k = 0; k < nBeds; ++k)
                if (std::isfinite(v[d][k]) && std::isfinite(v[0][k])) diff.push_back(v[d][k] - v[0][k]);
            Json dj = {{"label", beds[d][0].label}, {"paired_beds", int64_t(diff.size())}};
            if (diff.size() >= 2) {
                const double m = sampleMean(diff), h = studentTQuantile(0.5 + conf / 2, double(diff.size() - 1)) *
                                                           sampleStd(diff) / std::sqrt(double(diff.size()));
                dj["delta"] = m;
                dj["delta_ci"] = ciJson({m - h, m + h});
                dj["resolved"] = excludesZero({m - h, m + h});
            }
            qj["deltas"].push_back(dj);
        }
        out["quantities"][q.key] = qj;
    }
    out["quantities_where_beds_dominate"] = int64_t(dominated);
    for (size_t d = 1; d < beds.size(); ++d) {
        md << "### " << beds[d][0].label << " against " << beds[0][0].label << "\n\n"
           << "| quantity | " << beds[0][0].label << " (mean ± sd over beds) | " << beds[d][0].label
           << " (mean ± sd) | Δ (" << int(100 * conf + 0.5) << " % CI) | bed/run |\n|---|---|---|---|---|\n";
        for (const auto& [key, qj] : out["quantities"].items()) {
            const double sc = qj["scale"].get<double>();
            auto cell = [&](const Json& dj) {
                return fmt(sc * dj["mean"].get<double>()) + " ± " + fmt(sc * dj["sd_between_beds"].get<double>(), 2);
            };
            const Json& dj = qj["deltas"][d - 1];
            std::string delta = "n/a";
            if (dj.contains("delta")) {
                const Interval ci{sc * dj["delta_ci"][0].get<double>(), sc * dj["delta_ci"][1].get<double>()};
                const std::string txt = fmt(sc * dj["delta"].get<double>()) + " " + fmtCi(ci);
                delta = dj["resolved"].get<bool>() ? "**" + txt + "**" : txt;
            }
            const Json& r = qj["bed_sd_over_run_se"];
            md << "| " << qj["title"].get<std::string>() << " | " << cell(qj["designs"][0]) << " | " << cell(qj["designs"][d])
               << " | " << delta << " | " << (r.is_number() ? fmt(r.get<double>(), 2) + (qj["bed_spread_dominates"].get<bool>() ? " (beds dominate)" : "") : "—")
               << " |\n";
        }
        md << "\n";
    }
    md << "The spread between beds dominates one run's bootstrap error for " << dominated << " of the " << withSe
       << " statistics of the cuttings.\n\n";
}

}  // namespace rasp::compare
