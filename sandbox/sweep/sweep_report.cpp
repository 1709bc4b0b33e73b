// The analysis of a finished sweep (see sweep_report.h): per repeat the index matrices of the method,
// then their mean and standard deviation over repeats, the ranking, and the files. Everything written
// depends only on the definition and the case results (no times, no paths of OUT), so however the cases
// were run (-j, MPI ranks, interrupted and resumed) the files are byte-identical.
#include "sandbox/sweep/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/json.h"

namespace rasp {

namespace {
namespace sa = sensitivity;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, const char* f = "%.3g") {
    if (!std::isfinite(v)) return "n/a";
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

Json numberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json matrixJson(const std::vector<std::vector<double>>& m) {
    Json a = Json::array();
    for (const auto& row : m) {
        Json r = Json::array();
        for (double v : row) r.push_back(numberOrNull(v));
        a.push_back(r);
    }
    return a;
}

/// Mean and sample standard deviation over repeats of matrices [param][metric]; NaN entries skipped.
struct MatrixStats {
    std::vector<std::vector<double>> mean, std;
};
MatrixStats overRepeats(const std::vector<std::vector<std::vector<double>>>& perRepeat) {
    MatrixStats s;
    const size_t P = perRepeat.front().size(), M = perRepeat.front().front().size();
    s.mean.assign(P, std::vector<double>(M, kNaN));
    s.std = s.mean;
    for (size_t i = 0; i < P; ++i)
        for (size_t m = 0; m < M; ++m) {
            double sum = 0;
            int n = 0;
            for (const auto& r : perRepeat)
                if (std::isfinite(r[i][m])) { sum += r[i][m]; ++n; }
            if (n == 0) continue;
            const double mu = sum / n;
            s.mean[i][m] = mu;
            if (n < 2) continue;
            double q = 0;
            for (const auto& r : perRepeat)
                if (std::isfinite(r[i][m])) q += (r[i][m] - mu) * (r[i][m] - mu);
            s.std[i][m] = std::sqrt(q / (n - 1));
        }
    return s;
}

/// The study's normalisation (docs/sensitivity.md): every repeat's matrix divided by the largest finite
/// entry of the mean matrix, so the most sensitive parameter-metric pair is 1. Returns that largest entry.
using Matrices = std::vector<std::vector<std::vector<double>>>;
double normaliseByLargestMean(const Matrices& perRepeat, const MatrixStats& s, Matrices& index) {
    double top = 0;
    for (const auto& row : s.mean)
        for (double v : row)
            if (std::isfinite(v)) top = std::max(top, v);
    for (size_t r = 0; r < perRepeat.size(); ++r) {
        index[r] = perRepeat[r];
        for (auto& row : index[r])
            for (double& v : row) v = top > 0 ? v / top : v;
    }
    return top;
}

/// "| parameter | METRIC | ... |" and its separator row: the head of every parameters x metrics table.
void parameterTableHeader(std::ostream& md, const SweepDef& def) {
    md << "| parameter |";
    for (const auto& m : def.metrics) md << " " << m.name << " |";
    md << "\n|---|";
    for (size_t m = 0; m < def.metrics.size(); ++m) md << "---|";
    md << "\n";
}

}  // namespace

SweepDesign makeSweepDesign(const SweepDef& def) {
    const size_t P = def.parameters.size();
    // ---- design points --------------------------------------------------------------------------------
    SweepDesign d;
    d.oatPoint.resize(P);
    if (def.method == SweepMethod::Oat) {
        std::vector<double> base;
        for (const auto& p : def.parameters) base.push_back(p.base);
        d.values.push_back(base);
        for (size_t i = 0; i < P; ++i)
            for (double l : def.parameters[i].levels) {
                if (l == def.parameters[i].base) { d.oatPoint[i].push_back(0); continue; }  // the base run itself
                std::vector<double> q = base;
                q[i] = l;
                d.oatPoint[i].push_back(int(d.values.size()));
                d.values.push_back(q);
            }
    } else {
        const std::vector<std::vector<double>>* unit = nullptr;
        if (def.method == SweepMethod::Morris) {
            d.morris = sa::morrisDesign(int(P), def.morrisLevels, def.morrisTrajectories, def.morrisCandidates,
                                      def.designSeed);
            unit = &d.morris.points;
        } else {
            d.sobol = sa::sobolDesign(int(P), def.sobolSamples, def.designSeed);
            unit = &d.sobol.points;
        }
        for (const auto& u : *unit) {
            std::vector<double> q;
            for (size_t i = 0; i < P; ++i) q.push_back(def.parameters[i].atUnit(u[i]));
            d.values.push_back(q);
        }
    }

    return d;
}

namespace {
/// OUT/cases.csv: every case's parameter values and (finished cases) metric values.
void writeCasesCsv(const SweepDef& def, const SweepDesign& design, const std::vector<SweepCaseOutcome>& cases,
                   const std::string& outDir) {
    const size_t M = def.metrics.size();
    std::ostringstream csv;
    csv << "case,point,repeat,status";
    for (const auto& p : def.parameters) csv << "," << p.name;
    for (const auto& m : def.metrics) csv << "," << m.name;
    csv << "\n";
    for (size_t k = 0; k < cases.size(); ++k) {
        const SweepCaseOutcome& c = cases[k];
        csv << c.name << "," << c.point << "," << c.repeat << ","
            << (cases[k].ok ? "ok" : "failed");
        for (double v : design.values[size_t(c.point)]) csv << "," << Json(v).dump();
        for (size_t m = 0; m < M; ++m) csv << "," << (cases[k].ok ? Json(cases[k].values[m]).dump() : "");
        csv << "\n";
    }
    writeFileAtomic(outDir + "/cases.csv", csv.str());
}

/// y[point][repeat][metric]; NaN for failed cases.
Matrices caseValues(const SweepDef& def, const SweepDesign& design, const std::vector<SweepCaseOutcome>& cases) {
    const size_t M = def.metrics.size();
    const int R = def.repeats();
    Matrices y(design.values.size(), std::vector<std::vector<double>>(size_t(R), std::vector<double>(M, kNaN)));
    for (size_t k = 0; k < cases.size(); ++k)
        if (cases[k].ok) y[size_t(cases[k].point)][size_t(cases[k].repeat)] = cases[k].values;
    return y;
}

/// The head of sensitivity.json: the definition, the counts and the failed cases.
Json sweepDescription(const SweepDef& def, const SweepDesign& design, const std::vector<SweepCaseOutcome>& cases) {
    Json rep = Json::object();
    rep["sweep"] = def.file;
    rep["method"] = methodName(def.method);
    rep["base_scene"] = def.baseScene;
    rep["set"] = Json::array();
    for (const auto& s : def.sets) rep["set"].push_back(s);
    rep["parameters"] = Json::array();
    for (const auto& p : def.parameters) {
        Json pj = Json::object();
        pj["name"] = p.name;
        pj["key"] = p.key;
        if (def.method == SweepMethod::Oat) {
            pj["base"] = p.base;
            pj["levels"] = Json::array();
            for (double l : p.levels) pj["levels"].push_back(l);
        } else {
            pj["range"] = Json::array({p.lo, p.hi});
            pj["scale"] = p.logScale ? "log" : "linear";
        }
        rep["parameters"].push_back(pj);
    }
    rep["metrics"] = Json::array();
    for (const auto& m : def.metrics) {
        Json mj = Json::object();
        mj["name"] = m.name;
        mj["path"] = m.path;
        rep["metrics"].push_back(mj);
    }
    rep["repeats"] = int64_t(def.repeats());
    rep["seeds"] = Json::array();
    for (auto s : def.seeds) rep["seeds"].push_back(s);
    rep["design_points"] = int64_t(design.values.size());
    rep["cases"] = int64_t(cases.size());
    Json failedJ = Json::array();
    for (size_t k = 0; k < cases.size(); ++k)
        if (!cases[k].ok) {
            Json f = Json::object();
            f["case"] = cases[k].name;
            f["exit_code"] = int64_t(cases[k].exitCode);
            f["message"] = cases[k].message;
            failedJ.push_back(f);
        }
    rep["failed_cases"] = failedJ;
    return rep;
}

/// The index the ranking and the heat map use: its name, what it means, and its matrices
/// [repeat][param][metric].
struct SweepIndex {
    std::string name, meaning;
    Matrices perRepeat;
};

/// The metric m of every design point in repeat r.
std::vector<double> metricValuesOfRepeat(const Matrices& y, int r, size_t m) {
    std::vector<double> v;
    for (size_t j = 0; j < y.size(); ++j) v.push_back(y[j][size_t(r)][m]);
    return v;
}

/// OAT: the relative ranges, normalised; their matrices into rep["oat"].
SweepIndex oatIndex(const SweepDef& def, const SweepDesign& design, const Matrices& y, Json& rep) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();
    SweepIndex ix;
    ix.perRepeat.resize(static_cast<size_t>(R));
    ix.name = "normalised relative range";
    ix.meaning = "R = (max - min of the metric over the base and the parameter's levels) / |metric at base|, "
                 "divided by the largest mean R of the matrix";
    std::vector<std::vector<std::vector<double>>> rr(static_cast<size_t>(R));
    for (int r = 0; r < R; ++r) {
        rr[size_t(r)].assign(P, std::vector<double>(M, kNaN));
        for (size_t i = 0; i < P; ++i)
            for (size_t m = 0; m < M; ++m) {
                std::vector<double> atLevels;
                for (int j : design.oatPoint[i]) atLevels.push_back(y[size_t(j)][size_t(r)][m]);
                rr[size_t(r)][i][m] = sa::oatRelativeRange(y[0][size_t(r)][m], atLevels);
            }
    }
    const MatrixStats s = overRepeats(rr);
    const double top = normaliseByLargestMean(rr, s, ix.perRepeat);
    Json o = Json::object();
    o["relative_range_mean"] = matrixJson(s.mean);
    o["relative_range_std"] = matrixJson(s.std);
    o["normaliser"] = top;
    // Repeat-to-repeat scatter of the base run: the noise floor an effect must exceed.
    Json noise = Json::array();
    for (size_t m = 0; m < M; ++m) {
        std::vector<double> b;
        for (int r = 0; r < R; ++r)
            if (std::isfinite(y[0][size_t(r)][m])) b.push_back(y[0][size_t(r)][m]);
        double mu = 0, q = 0;
        for (double v : b) mu += v;
        mu /= std::max<size_t>(b.size(), 1);
        for (double v : b) q += (v - mu) * (v - mu);
        noise.push_back(b.size() >= 2 && mu != 0 ? Json(std::sqrt(q / double(b.size() - 1)) / std::abs(mu)) : Json(nullptr));
    }
    o["base_relative_std_over_repeats"] = noise;
    rep["oat"] = o;
    return ix;
}

/// Morris: mu* relative to the metric's mean, normalised; mu, mu*, sigma into rep["morris"].
SweepIndex morrisIndex(const SweepDef& def, const SweepDesign& design, const Matrices& y, Json& rep) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();
    SweepIndex ix;
    ix.perRepeat.resize(static_cast<size_t>(R));
    ix.name = "normalised mu*";
    ix.meaning = "mu* / |mean of the metric over the design| (the mean absolute change of the metric over "
                 "the whole parameter range, relative), divided by the largest mean of the matrix";
    std::vector<std::vector<std::vector<double>>> mu(static_cast<size_t>(R)), muStar(static_cast<size_t>(R)), sigma(static_cast<size_t>(R)), rel(static_cast<size_t>(R));
    for (int r = 0; r < R; ++r) {
        for (auto* mat : {&mu, &muStar, &sigma, &rel}) (*mat)[size_t(r)].assign(P, std::vector<double>(M, kNaN));
        for (size_t m = 0; m < M; ++m) {
            const std::vector<double> v = metricValuesOfRepeat(y, r, m);
            const sa::MorrisIndices mi = sa::morrisIndices(design.morris, v);
            double mean = 0;
            int n = 0;
            for (double x : v)
                if (std::isfinite(x)) { mean += x; ++n; }
            mean = n ? mean / n : kNaN;
            for (size_t i = 0; i < P; ++i) {
                mu[size_t(r)][i][m] = mi.mu[i];
                muStar[size_t(r)][i][m] = mi.muStar[i];
                sigma[size_t(r)][i][m] = mi.sigma[i];
                rel[size_t(r)][i][m] = (std::isfinite(mean) && mean != 0) ? mi.muStar[i] / std::abs(mean) : kNaN;
            }
        }
    }
    const MatrixStats sRel = overRepeats(rel);
    const double top = normaliseByLargestMean(rel, sRel, ix.perRepeat);
    Json o = Json::object();
    o["trajectories"] = int64_t(def.morrisTrajectories);
    o["levels"] = int64_t(def.morrisLevels);
    o["delta"] = design.morris.delta;
    o["units"] = "metric units per full parameter range (elementary effects in unit coordinates)";
    const MatrixStats a = overRepeats(mu), b = overRepeats(muStar), c = overRepeats(sigma);
    o["mu_mean"] = matrixJson(a.mean);
    o["mu_std"] = matrixJson(a.std);
    o["mu_star_mean"] = matrixJson(b.mean);
    o["mu_star_std"] = matrixJson(b.std);
    o["sigma_mean"] = matrixJson(c.mean);
    o["sigma_std"] = matrixJson(c.std);
    o["mu_star_relative_mean"] = matrixJson(sRel.mean);
    o["normaliser"] = top;
    rep["morris"] = o;
    return ix;
}

/// Sobol: the total-effect indices; first-order and total ones into rep["sobol"].
SweepIndex sobolIndex(const SweepDef& def, const SweepDesign& design, const Matrices& y, Json& rep) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();
    SweepIndex ix;
    ix.perRepeat.resize(static_cast<size_t>(R));
    ix.name = "total-effect index S_T";
    ix.meaning = "Jansen total-effect Sobol index (share of the metric's variance the parameter takes part in)";
    std::vector<std::vector<std::vector<double>>> first(static_cast<size_t>(R)), total(static_cast<size_t>(R));
    for (int r = 0; r < R; ++r) {
        first[size_t(r)].assign(P, std::vector<double>(M, kNaN));
        total[size_t(r)] = first[size_t(r)];
        for (size_t m = 0; m < M; ++m) {
            const sa::SobolIndices si = sa::sobolIndices(design.sobol, metricValuesOfRepeat(y, r, m));
            for (size_t i = 0; i < P; ++i) {
                first[size_t(r)][i][m] = si.first[i];
                total[size_t(r)][i][m] = si.total[i];
            }
        }
        ix.perRepeat[size_t(r)] = total[size_t(r)];
    }
    const MatrixStats a = overRepeats(first), b = overRepeats(total);
    Json o = Json::object();
    o["samples"] = int64_t(def.sobolSamples);
    o["first_mean"] = matrixJson(a.mean);
    o["first_std"] = matrixJson(a.std);
    o["total_mean"] = matrixJson(b.mean);
    o["total_std"] = matrixJson(b.std);
    rep["sobol"] = o;
    return ix;
}

/// Ranking: the mean index over the metrics, per repeat, then mean and std over repeats; order is
/// (score or -1, parameter), highest first, ties in parameter order.
struct SweepRanking {
    std::vector<std::pair<double, size_t>> order;
    std::vector<double> score, scoreStd;
};

SweepRanking rankParameters(const SweepDef& def, const Matrices& index) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();
    SweepRanking rk;
    std::vector<std::pair<double, size_t>>& order = rk.order;
    std::vector<double>& score = rk.score;
    std::vector<double>& scoreStd = rk.scoreStd;
    score.assign(P, kNaN);
    scoreStd.assign(P, kNaN);
    for (size_t i = 0; i < P; ++i) {
        std::vector<double> perRepeat;
        for (int r = 0; r < R; ++r) {
            double s = 0;
            int n = 0;
            for (size_t m = 0; m < M; ++m)
                if (std::isfinite(index[size_t(r)][i][m])) { s += index[size_t(r)][i][m]; ++n; }
            if (n) perRepeat.push_back(s / n);
        }
        if (perRepeat.empty()) continue;
        double mu = 0;
        for (double v : perRepeat) mu += v;
        mu /= double(perRepeat.size());
        score[i] = mu;
        if (perRepeat.size() >= 2) {
            double q = 0;
            for (double v : perRepeat) q += (v - mu) * (v - mu);
            scoreStd[i] = std::sqrt(q / double(perRepeat.size() - 1));
        }
    }
    for (size_t i = 0; i < P; ++i) order.push_back({std::isfinite(score[i]) ? score[i] : -1.0, i});
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    return rk;
}

Json rankingJson(const SweepDef& def, const SweepRanking& rk) {
    Json ranking = Json::array();
    for (const auto& [s, i] : rk.order) {
        Json e = Json::object();
        e["parameter"] = def.parameters[i].name;
        e["score"] = numberOrNull(rk.score[i]);
        e["score_std_over_repeats"] = numberOrNull(rk.scoreStd[i]);
        ranking.push_back(e);
    }
    return ranking;
}

/// sensitivity.md: the index table (mean +- std over repeats) and the ranking.
void mdIndexAndRanking(std::ostream& md, const SweepDef& def, const SweepIndex& ix, const MatrixStats& idx,
                       const SweepRanking& rk) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();
    md << "## " << ix.name << " (parameters x metrics)\n\n" << ix.meaning << "."
       << (R > 1 ? " Entries are the mean over repeats +- the standard deviation over repeats." : "") << "\n\n";
    parameterTableHeader(md, def);
    for (size_t i = 0; i < P; ++i) {
        md << "| " << def.parameters[i].name << " |";
        for (size_t m = 0; m < M; ++m) {
            md << " " << fmt(idx.mean[i][m], "%.2f");
            if (R > 1) md << " +- " << fmt(idx.std[i][m], "%.2f");
            md << " |";
        }
        md << "\n";
    }
    md << "\n## Ranking (mean index over the metrics)\n\n| rank | parameter | score |" << (R > 1 ? " std over repeats |" : "")
       << "\n|---|---|---|" << (R > 1 ? "---|" : "") << "\n";
    for (size_t k = 0; k < rk.order.size(); ++k) {
        const size_t i = rk.order[k].second;
        md << "| " << k + 1 << " | " << def.parameters[i].name << " | " << fmt(rk.score[i], "%.2f") << " |";
        if (R > 1) md << " " << fmt(rk.scoreStd[i], "%.2f") << " |";
        md << "\n";
    }
}

/// sensitivity.md: the method's own figures (OAT base values, Morris mu/mu*/sigma, Sobol S_i).
void mdMethodDetails(std::ostream& md, const SweepDef& def, const Matrices& y, const Json& rep) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    if (def.method == SweepMethod::Oat) {
        md << "\n## Metric at the base point and levels\n\n| metric | base value (repeat 0) | base scatter over repeats (relative std) |\n|---|---|---|\n";
        for (size_t m = 0; m < M; ++m)
            md << "| " << def.metrics[m].name << " (`" << def.metrics[m].path << "`) | " << fmt(y[0][0][m], "%.4g") << " | "
               << (rep["oat"]["base_relative_std_over_repeats"][m].is_null()
                       ? std::string("n/a")
                       : fmt(rep["oat"]["base_relative_std_over_repeats"][m].get<double>(), "%.3f"))
               << " |\n";
        md << "\nRelative ranges R before normalisation (normaliser " << fmt(rep["oat"]["normaliser"].get<double>(), "%.4g")
           << "): see `sensitivity.json` (oat.relative_range_mean).\n";
    } else if (def.method == SweepMethod::Morris) {
        md << "\n## Morris mu* and sigma (metric units per full parameter range)\n\n| parameter | metric | mu | mu* | sigma |\n|---|---|---|---|---|\n";
        const Json& o = rep["morris"];
        for (size_t i = 0; i < P; ++i)
            for (size_t m = 0; m < M; ++m) {
                auto cell = [&](const char* k) {
                    const Json& v = o[k][i][m];
                    return v.is_null() ? std::string("n/a") : fmt(v.get<double>(), "%.4g");
                };
                md << "| " << def.parameters[i].name << " | " << def.metrics[m].name << " | " << cell("mu_mean") << " | "
                   << cell("mu_star_mean") << " | " << cell("sigma_mean") << " |\n";
            }
    } else {
        md << "\n## First-order Sobol indices S_i\n\n";
        parameterTableHeader(md, def);
        for (size_t i = 0; i < P; ++i) {
            md << "| " << def.parameters[i].name << " |";
            for (size_t m = 0; m < M; ++m) {
                const Json& v = rep["sobol"]["first_mean"][i][m];
                md << " " << (v.is_null() ? std::string("n/a") : fmt(v.get<double>(), "%.2f")) << " |";
            }
            md << "\n";
        }
    }
}

/// The text of sensitivity.md.
std::string sensitivityMarkdown(const SweepDef& def, const SweepDesign& design, size_t nCases, const Matrices& y,
                                const Json& rep, const SweepIndex& ix, const MatrixStats& idx, const SweepRanking& rk) {
    const size_t P = def.parameters.size(), M = def.metrics.size();
    const int R = def.repeats();
    const Json& failedJ = rep["failed_cases"];
    std::ostringstream md;
    md << "# Sensitivity analysis: " << def.file << "\n\n";
    md << "Method **" << methodName(def.method) << "**, " << P << " parameters, " << M << " metrics, " << design.values.size()
       << " design points x " << R << (R == 1 ? " repeat" : " repeats (random beds)") << " = " << nCases
       << " cases, " << failedJ.size() << " failed. Base scene `" << def.baseScene << "`.\n\n";
    mdIndexAndRanking(md, def, ix, idx, rk);
    mdMethodDetails(md, def, y, rep);
    if (failedJ.size() > 0) {
        md << "\n## Failed cases (left out of the indices)\n\n| case | exit code | last log line |\n|---|---|---|\n";
        for (const auto& f : failedJ)
            md << "| " << f["case"].get<std::string>() << " | " << f["exit_code"].get<int64_t>() << " | " << f["message"].get<std::string>() << " |\n";
    }
    md << "\nPlots: `sensitivity_heatmap.png`" << (def.method == SweepMethod::Morris ? ", `sensitivity_morris.png`" : "")
       << ". Case values: `cases.csv`. Method and normalisation: docs/sensitivity.md.\n";
    return md.str();
}
}  // namespace

std::vector<std::pair<std::string, double>> writeSweepReport(const SweepDef& def, const SweepDesign& design,
                                                             const std::vector<SweepCaseOutcome>& cases,
                                                             const std::string& outDir) {
    writeCasesCsv(def, design, cases, outDir);
    const Matrices y = caseValues(def, design, cases);

    Json rep = sweepDescription(def, design, cases);
    const SweepIndex ix = def.method == SweepMethod::Oat      ? oatIndex(def, design, y, rep)
                          : def.method == SweepMethod::Morris ? morrisIndex(def, design, y, rep)
                                                              : sobolIndex(def, design, y, rep);
    const MatrixStats idx = overRepeats(ix.perRepeat);
    rep["index"]["name"] = ix.name;
    rep["index"]["meaning"] = ix.meaning;
    rep["index"]["mean"] = matrixJson(idx.mean);
    rep["index"]["std_over_repeats"] = matrixJson(idx.std);
    const SweepRanking rk = rankParameters(def, ix.perRepeat);
    rep["ranking"] = rankingJson(def, rk);

    writeFileAtomic(outDir + "/sensitivity.json", dumpJson(rep) + "\n");
    writeFileAtomic(outDir + "/sensitivity.md", sensitivityMarkdown(def, design, cases.size(), y, rep, ix, idx, rk));
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [s, i] : rk.order) out.push_back({def.parameters[i].name, rk.score[i]});
    return out;
}

}  // namespace rasp
