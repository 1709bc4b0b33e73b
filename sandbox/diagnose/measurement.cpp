#include "sandbox/diagnose/measurement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "sandbox/core/errors.h"
#include "sandbox/core/yaml_reader.h"
#include "sandbox/diagnose/diagnosis_kind.h"

namespace rasp {

namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> splitComma(const std::string& line) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream in(line);
    while (std::getline(in, cur, ',')) out.push_back(trim(cur));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
}

/// The CSV format of a registered kind (a kind set by hand to an unknown name is a caller's error).
const DataFormat& formatOf(const std::string& kind) {
    const DiagnosisKind* k = findDiagnosisKind(kind);
    if (!k) throw InputError("unknown measurement kind '" + kind + "'");
    return k->data;
}

/// A per-trial CSV (DataFormat::optionalColumns): `id,key` then any of the optional columns, one row per
/// trial, an empty field for a quantity not measured in that trial (digitised figures measure different
/// quantities at different incidences).
void parseRowCsv(std::istream& in, int lineNo, const std::vector<std::string>& header, const std::string& file,
                 const DataFormat& format, Measurement& m) {
    const std::vector<std::string>& fixed = format.layouts[0];
    std::string optional;
    for (const auto& c : format.optionalColumns) optional += (optional.empty() ? "" : ", ") + c;
    const std::string want = join(fixed) + " followed by one or more of " + optional;
    if (header.size() < fixed.size() + 1 || !std::equal(fixed.begin(), fixed.end(), header.begin()))
        throw InputError(file + ":" + std::to_string(lineNo) + ": expected the header " + want + " for kind " + m.kind +
                         ", found '" + join(header) + "'");
    std::vector<size_t> which;  // index into optionalColumns per quantity column
    for (size_t c = fixed.size(); c < header.size(); ++c) {
        const auto it = std::find(format.optionalColumns.begin(), format.optionalColumns.end(), header[c]);
        if (it == format.optionalColumns.end())
            throw InputError(file + ":" + std::to_string(lineNo) + ": unknown column '" + header[c] + "' for kind " +
                             m.kind + "; expected " + want);
        if (std::find(m.rowColumns.begin(), m.rowColumns.end(), header[c]) != m.rowColumns.end())
            throw InputError(file + ":" + std::to_string(lineNo) + ": column '" + header[c] + "' appears twice");
        m.rowColumns.push_back(header[c]);
        which.push_back(size_t(it - format.optionalColumns.begin()));
    }
    std::string line;
    int row = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string tl = trim(line);
        if (tl.empty() || tl[0] == '#') continue;
        ++row;
        const std::string where = file + ":" + std::to_string(lineNo) + " (row " + std::to_string(row) + ")";
        const auto f = splitComma(line);
        if (f.size() != header.size())
            throw InputError(where + ": expected " + std::to_string(header.size()) + " fields (" + join(header) +
                             "), found " + std::to_string(f.size()));
        if (f[0].empty()) throw InputError(where + ": empty " + header[0] + " id");
        auto number = [&](size_t c) {
            const char* s = f[c].c_str();
            char* end = nullptr;
            const double v = std::strtod(s, &end);
            if (f[c].empty() || end == s || *end != '\0' || !std::isfinite(v))
                throw InputError(where + ", column " + header[c] + ": expected a finite number, found '" + f[c] + "'");
            return v;
        };
        MeasuredRow r;
        r.id = f[0];
        r.line = lineNo;
        r.key = number(1);
        if (!(r.key >= format.keyMin && r.key < format.keyMax))
            throw InputError(where + ", column " + header[1] + ": expected a value in [" + std::to_string(int(format.keyMin)) +
                             ", " + std::to_string(int(format.keyMax)) + "), found " + f[1]);
        bool any = false;
        for (size_t c = 0; c < which.size(); ++c) {
            const size_t col = fixed.size() + c;
            if (f[col].empty()) { r.values.push_back(std::numeric_limits<double>::quiet_NaN()); continue; }
            const double v = number(col);
            const double bound = which[c] < format.optionalMaxAbs.size() ? format.optionalMaxAbs[which[c]] : 0.0;
            if (bound > 0 && std::abs(v) > bound) {
                char b[32];
                std::snprintf(b, sizeof b, "%g", bound);
                throw InputError(where + ", column " + header[col] + ": expected |value| <= " + b + ", found " + f[col] +
                                 (bound <= 2 ? " (percent? a ratio is a fraction, e.g. 0.85)" : ""));
            }
            r.values.push_back(v);
            any = true;
        }
        if (!any) throw InputError(where + ": no measured value in this row (all of " + join(m.rowColumns) + " empty)");
        for (const MeasuredRow& o : m.rows)
            if (o.id == r.id)
                throw InputError(where + ": trial '" + r.id + "' appears twice (first at line " + std::to_string(o.line) + ")");
        m.rows.push_back(r);
    }
    if (row == 0) throw InputError(file + ": no data rows after the header");
}

}  // namespace

void parseMeasurementCsv(const std::string& text, const std::string& file, Measurement& m) {
    std::istringstream in(text);
    std::string line;
    int lineNo = 0;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!trim(line).empty() && trim(line)[0] != '#') { header = splitComma(line); break; }
    }
    const DataFormat& format = formatOf(m.kind);
    if (!format.optionalColumns.empty()) {
        if (header.empty()) throw InputError(file + ": empty file; expected a header line");
        parseRowCsv(in, lineNo, header, file, format, m);
        return;
    }
    const auto& allowed = format.layouts;
    std::string expected;
    for (const auto& l : allowed) expected += (expected.empty() ? "" : " or ") + join(l);
    if (header.empty()) throw InputError(file + ": empty file; expected a header line " + expected);
    std::vector<std::string> cols;
    for (const auto& l : allowed)
        if (l == header) cols = l;
    if (cols.empty())
        throw InputError(file + ":" + std::to_string(lineNo) + ": expected the header " + expected + " for kind " +
                         m.kind + ", found '" + join(header) + "'");
    const bool angles = cols.size() > 1 && cols[1] == "angle_deg";
    const bool masses = cols.back() == "sled_mass_kg";
    m.hasX = std::find(cols.begin(), cols.end(), "x") != cols.end();
    m.hasY = std::find(cols.begin(), cols.end(), "y") != cols.end();
    std::map<std::string, size_t> seriesIndex;
    int row = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        const std::string tl = trim(line);
        if (tl.empty() || tl[0] == '#') continue;
        ++row;
        const std::string where = file + ":" + std::to_string(lineNo) + " (row " + std::to_string(row) + ")";
        const auto f = splitComma(line);
        if (f.size() != cols.size())
            throw InputError(where + ": expected " + std::to_string(cols.size()) + " fields (" + join(cols) +
                             "), found " + std::to_string(f.size()));
        if (f[0].empty()) throw InputError(where + ": empty " + cols[0] + " id");
        std::vector<double> v(cols.size(), 0.0);
        for (size_t c = 1; c < cols.size(); ++c) {
            const char* s = f[c].c_str();
            char* end = nullptr;
            v[c] = std::strtod(s, &end);
            if (f[c].empty() || end == s || *end != '\0')
                throw InputError(where + ", column " + cols[c] + ": expected a number, found '" + f[c] + "'");
            if (!std::isfinite(v[c]))
                throw InputError(where + ", column " + cols[c] + ": expected a finite number, found '" + f[c] + "'");
        }
        if (angles) {
            if (!(v[1] > 0 && v[1] < 90))
                throw InputError(where + ", column angle_deg: expected an angle in (0, 90) degrees, found " + f[1]);
            if (masses) {
                // A lab sled or sphere: grams written as kilograms would be ≥ 1000× too heavy.
                if (!(v[2] > 0 && v[2] <= 10))
                    throw InputError(where + ", column sled_mass_kg: expected a body mass in (0, 10] kg, found " + f[2] +
                                     (v[2] > 10 ? " (grams? the file must be in SI units, kg)" : ""));
                m.angleMass.push_back(v[2]);
            }
            m.angles.emplace_back(f[0], v[1]);
            m.angleLine.push_back(lineNo);
            continue;
        }
        const double t = v[1];
        if (t < 0 || t > format.maxTime)
            throw InputError(where + ", column t: expected a time in [0, " + std::to_string(int(format.maxTime)) +
                             "] s, found " + f[1] + (t > format.maxTime ? " (milliseconds? the file must be in SI units, s)" : ""));
        for (size_t c = 2; c < cols.size(); ++c)
            if (std::abs(v[c]) > format.maxPosition)
                throw InputError(where + ", column " + cols[c] + ": |" + cols[c] + "| = " + f[c] + " m exceeds " +
                                 std::to_string(int(format.maxPosition)) + " m for a " + m.kind +
                                 " (millimetres? the file must be in SI units, m)");
        auto [it, fresh] = seriesIndex.emplace(f[0], m.series.size());
        if (fresh) {
            m.series.emplace_back();
            m.series.back().id = f[0];
        }
        MeasuredSeries& s = m.series[it->second];
        if (!s.t.empty() && !(t > s.t.back()))
            throw InputError(where + ", column t: time must increase within " + cols[0] + " '" + f[0] +
                             "', found " + f[1] + " after " + std::to_string(s.t.back()) + " (line " +
                             std::to_string(s.line.back()) + ")");
        s.t.push_back(t);
        size_t c = 2;
        s.x.push_back(m.hasX ? v[c++] : 0.0);
        s.y.push_back(m.hasY ? v[c++] : 0.0);
        s.z.push_back(v[c]);
        s.line.push_back(lineNo);
    }
    if (row == 0) throw InputError(file + ": no data rows after the header");
    for (const auto& s : m.series)
        if (s.t.size() < 3)
            throw InputError(file + ": " + cols[0] + " '" + s.id + "' has " + std::to_string(s.t.size()) +
                             " samples (line " + std::to_string(s.line.front()) + "); at least 3 are needed");
}

namespace {

/// `impact_speed_m_s` and `noise: {column: σ}` of the per-trial kinds (oblique_impact), required there
/// (other kinds do not accept the keys); every measured column needs its σ (no silent default), and only those.
void readPerTrialKeys(const YamlNode& root, const std::string& kind, Measurement& m) {
    if (formatOf(kind).optionalColumns.empty()) return;  // the other kinds' key list has neither (loadMeasurement)
    m.impactSpeed = root.requireDouble("impact_speed_m_s", "impact speed [m/s] of every trial", Range::positive());
    if (*m.impactSpeed > 100)
        root.at("impact_speed_m_s", "").fail("expected an impact speed in m/s (<= 100), found " +
                                             root.at("impact_speed_m_s", "").describe() + " (mm/s? cm/s?)");
    const YamlNode noise = root.at("noise", "1 sigma uncertainty of each measured column, e.g. {vt_ratio: 0.02}");
    noise.expectMap(m.rowColumns);
    for (const std::string& c : m.rowColumns)
        m.columnNoise[c] = noise.requireDouble(c, "1 sigma uncertainty of column " + c + " in its unit", Range::positive());
}

}  // namespace

Measurement loadMeasurement(const std::string& path) {
    YamlDocument doc = YamlDocument::fromFile(path);
    const YamlNode root = doc.root();
    Measurement m;
    m.file = path;
    const std::string kind = root.requireEnum("kind", "kind of measurement", diagnosisKindNames());
    // Keys by kind: the per-trial kinds (oblique_impact) state the impact speed and a noise per column.
    std::vector<std::string> keys = {"kind", "scene", "data", "noise_m", "noise_deg"};
    if (!formatOf(kind).optionalColumns.empty()) keys = {"kind", "scene", "data", "noise", "impact_speed_m_s"};
    root.expectMap(keys);
    m.kind = kind;
    const fs::path dir = fs::path(path).parent_path();
    // The scene: relative to the measurement file, else to the working directory (repository examples
    // name scenes/…); if neither exists, the error lists both.
    const YamlNode sceneNode = root.at("scene", "baseline scene file");
    const std::string scene = sceneNode.asString();
    const fs::path nearFile = dir / scene;
    if (fs::exists(nearFile)) m.scenePath = nearFile.string();
    else if (fs::exists(scene)) m.scenePath = scene;
    else sceneNode.fail("cannot find scene '" + scene + "' (looked for " + nearFile.string() + " and ./" + scene + ")");
    const YamlNode dataNode = root.at("data", "CSV file of the measured data, relative to this file");
    m.dataPath = (dir / dataNode.asString()).string();
    m.noise = root.optionalDouble("noise_m", Range::positive());
    if (m.noise && *m.noise > 0.01)
        root.at("noise_m", "").fail("expected a tracker uncertainty in metres (< 0.01 m), found " +
                                    root.at("noise_m", "").describe() + " (millimetres?)");
    m.noiseDeg = root.optionalDouble("noise_deg", Range::positive());
    if (m.noiseDeg && !formatOf(kind).angleNoise) {
        std::string angleKinds;
        for (const std::string& k : diagnosisKindNames())
            if (formatOf(k).angleNoise) angleKinds += (angleKinds.empty() ? "" : " or ") + k;
        root.at("noise_deg", "").fail("noise_deg (angle uncertainty) applies to kind " + angleKinds + " only, found kind " +
                                      kind);
    }
    if (m.noiseDeg && *m.noiseDeg > 5)
        root.at("noise_deg", "").fail("expected an angle uncertainty in degrees (<= 5), found " +
                                      root.at("noise_deg", "").describe());
    std::ifstream f(m.dataPath, std::ios::binary);
    if (!f) dataNode.fail("cannot read data file '" + m.dataPath + "'");
    std::stringstream ss;
    ss << f.rdbuf();
    parseMeasurementCsv(ss.str(), m.dataPath, m);
    readPerTrialKeys(root, kind, m);
    return m;
}

}  // namespace rasp
