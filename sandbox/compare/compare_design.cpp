#include "sandbox/compare/compare_design.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "sandbox/core/errors.h"

namespace rasp::compare {

namespace {
/// Finite values only: footage cannot observe every angle (NaN in metrics.csv), and such a metric is
/// then compared over the cuttings that have it, or reported n/a.
std::vector<double> finite(const std::vector<double>& v) {
    std::vector<double> out;
    for (double x : v)
        if (std::isfinite(x)) out.push_back(x);
    return out;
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
}  // namespace

const Json& member(const Json& j, const char* key) {
    static const Json kNull;
    return j.is_object() && j.contains(key) ? j[key] : kNull;
}

std::string fmt(double v, int prec) {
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




void readDesign(Design& d) {
    readCuttings(d);
    d.metrics = readJsonFile(d.dir + "/metrics.json");
    d.speed = finite(d.speed);
    d.elevation = finite(d.elevation);
    d.azimuth = finite(d.azimuth);
}

}  // namespace rasp::compare
