#include "sandbox/interop/liggghts_dump.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"

namespace rasp {

namespace {

/// Lines of a text file; InputError "cannot read" if missing.
std::vector<std::string> lines(const std::string& path) {
    const std::string text = readWholeFile(path);
    std::vector<std::string> out;
    std::stringstream ss(text);
    for (std::string l; std::getline(ss, l);) out.push_back(l);
    return out;
}

[[noreturn]] void bad(const std::string& path, size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

/// The whitespace-separated numbers of a line; false if a field is not a finite number.
bool numbers(const std::string& l, std::vector<double>& out) {
    out.clear();
    const char* p = l.c_str();
    char* end = nullptr;
    while (true) {
        while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
        if (!*p) return true;
        errno = 0;
        const double v = std::strtod(p, &end);
        if (end == p || errno == ERANGE || !std::isfinite(v)) return false;
        out.push_back(v);
        p = end;
    }
}

}  // namespace

DumpFrame readDumpFrame(const std::string& path, size_t atoms) {
    const std::vector<std::string> L = lines(path);
    auto need = [&](size_t i, const char* what) {
        if (i >= L.size()) bad(path, L.size(), std::string("file ends early: expected ") + what + " (a truncated dump)");
        return L[i];
    };
    DumpFrame f;
    if (need(0, "ITEM: TIMESTEP").rfind("ITEM: TIMESTEP", 0) != 0) bad(path, 1, "expected 'ITEM: TIMESTEP', found '" + L[0] + "'");
    f.step = std::strtoll(need(1, "the step").c_str(), nullptr, 10);
    if (need(2, "ITEM: NUMBER OF ATOMS").rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
        bad(path, 3, "expected 'ITEM: NUMBER OF ATOMS', found '" + L[2] + "'");
    const long long n = std::strtoll(need(3, "the atom count").c_str(), nullptr, 10);
    if (n != (long long)atoms)
        bad(path, 4, "expected " + std::to_string(atoms) + " atoms (the exported particles), found " + L[3] +
                         " (atoms lost or added in the run?)");
    size_t h = 4;
    while (h < L.size() && L[h].rfind("ITEM: ATOMS", 0) != 0) ++h;
    const std::string head = need(h, "ITEM: ATOMS");
    std::vector<std::string> cols;
    {
        std::stringstream ss(head.substr(std::strlen("ITEM: ATOMS")));
        for (std::string c; ss >> c;) cols.push_back(c);
    }
    auto col = [&](const char* name) {
        for (size_t i = 0; i < cols.size(); ++i)
            if (cols[i] == name) return int(i);
        bad(path, h + 1, std::string("expected a column '") + name + "' in '" + head + "'");
    };
    const int cid = col("id"), cx = col("x"), cy = col("y"), cz = col("z"), cvx = col("vx"), cvy = col("vy"), cvz = col("vz"),
              cwx = col("omegax"), cwy = col("omegay"), cwz = col("omegaz"), cr = col("radius");
    f.x.assign(atoms, Vec3::Zero());
    f.v = f.x;
    f.omega = f.x;
    f.radius.assign(atoms, 0.0);
    std::vector<char> seen(atoms, 0);
    std::vector<double> num;
    for (size_t k = 0; k < atoms; ++k) {
        const size_t li = h + 1 + k;
        const std::string& l = need(li, "an atom line");
        if (!numbers(l, num) || num.size() != cols.size())
            bad(path, li + 1, "expected " + std::to_string(cols.size()) + " numbers, found '" + l + "' (a truncated dump?)");
        const long long id = std::llround(num[size_t(cid)]);
        if (id < 1 || id > (long long)atoms || seen[size_t(id - 1)])
            bad(path, li + 1, "atom id " + std::to_string(id) + " out of range 1.." + std::to_string(atoms) + " or repeated");
        const size_t i = size_t(id - 1);
        seen[i] = 1;
        f.x[i] = Vec3(num[size_t(cx)], num[size_t(cy)], num[size_t(cz)]);
        f.v[i] = Vec3(num[size_t(cvx)], num[size_t(cvy)], num[size_t(cvz)]);
        f.omega[i] = Vec3(num[size_t(cwx)], num[size_t(cwy)], num[size_t(cwz)]);
        f.radius[i] = num[size_t(cr)];
    }
    return f;
}

std::vector<AveTimeRow> readAveTime(const std::string& path, size_t values) {
    const std::vector<std::string> L = lines(path);
    std::vector<AveTimeRow> rows;
    std::vector<double> num;
    for (size_t i = 0; i < L.size(); ++i) {
        if (L[i].empty() || L[i][0] == '#') continue;
        if (!numbers(L[i], num) || num.size() != values + 1)
            bad(path, i + 1, "expected the step and " + std::to_string(values) + " numbers, found '" + L[i] + "'");
        rows.push_back({std::llround(num[0]), std::vector<double>(num.begin() + 1, num.end())});
    }
    return rows;
}

LiggghtsLog readLiggghtsLog(const std::string& path, int expectedRuns) {
    const std::vector<std::string> L = lines(path);
    LiggghtsLog g;
    const std::regex loop(R"(Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps)");
    for (size_t i = 0; i < L.size(); ++i) {
        if (L[i].find("ERROR") != std::string::npos) bad(path, i + 1, "the LIGGGHTS run failed: " + L[i]);
        std::smatch m;
        if (std::regex_search(L[i], m, loop)) {
            g.loopSeconds += std::strtod(m[1].str().c_str(), nullptr);
            g.procs = std::atoi(m[2].str().c_str());
            g.steps += std::strtoll(m[3].str().c_str(), nullptr, 10);
            ++g.runs;
        }
    }
    if (g.runs < expectedRuns)
        bad(path, L.size(), "the run is not finished: " + std::to_string(g.runs) + " of the deck's " +
                                std::to_string(expectedRuns) + " `run` commands completed (expected a 'Loop time of' line for each)");
    return g;
}

}  // namespace rasp
