#pragma once
// Independent truth from another DEM code: LIGGGHTS 3.8 (Debian package `liggghts`, run as
// `liggghts -in DECK`), for the hidden-effect tests of `sandbox diagnose` whose data our engine's formulas
// did not make (issue 20). LIGGGHTS's granular Hertz model ("pair_style gran model hertz tangential
// history", "fix wall/gran" with a plane primitive) is a separate implementation: its own integrator,
// contact detection, and its damping from the restitution (γ_n = −2 sqrt(5/6) β sqrt(S_n m*) with
// β = ln e / sqrt(ln² e + π²), the normal force not clamped at zero), so its realised restitution is
// not its input e; the tests measure what LIGGGHTS realised instead of assuming it.
//
// Each deck runs every trial at once: spheres 2 cm apart in y (they never meet) over one wall. The
// results are printed as "RESULT i vx vy vz wx wy wz" lines (one per sphere) or dumped every `every`
// steps as "id x y z vx vy vz".
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/core/subprocess.h"

namespace rasp::test::liggghts {

/// LIGGGHTS is on PATH and runs an empty deck.
inline bool available() {
    const ExitStatus s = runProgram({"liggghts", "-in", "/dev/null", "-log", "none", "-screen", "none"}, ChildStdout::Discard);
    return s.ok();
}

/// Materials of a sphere (type 1) on a wall (type 2), and their pair (the same coefficients for 1–1).
struct Pair {
    double youngsSphere = 0, poissonSphere = 0, youngsWall = 0, poissonWall = 0;
    double restitution = 0, friction = 0;
    double radius = 0, density = 0;
};

/// The deck's header: SI units, hard particles allowed (E > 1 GPa), the Hertz–Mindlin model with history,
/// a wall z = 0 of type 2.
inline std::string header(const Pair& p, double dt) {
    std::ostringstream d;
    d.precision(12);
    d << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate single vel yes\n"
      << "units si\nhard_particles yes\nregion domain block -0.05 0.5 -0.05 0.5 -0.01 0.5 units box\n"
      << "create_box 2 domain\nneighbor 0.0005 bin\nneigh_modify delay 0\n"
      << "fix m1 all property/global youngsModulus peratomtype " << p.youngsSphere << " " << p.youngsWall << "\n"
      << "fix m2 all property/global poissonsRatio peratomtype " << p.poissonSphere << " " << p.poissonWall << "\n"
      << "fix m3 all property/global coefficientRestitution peratomtypepair 2 " << p.restitution << " " << p.restitution
      << " " << p.restitution << " " << p.restitution << "\n"
      << "fix m4 all property/global coefficientFriction peratomtypepair 2 " << p.friction << " " << p.friction << " "
      << p.friction << " " << p.friction << "\n"
      << "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep " << dt << "\n"
      << "fix wall all wall/gran model hertz tangential history primitive type 2 zplane 0.0\n";
    return d.str();
}

/// Adds sphere `id` (1-based) at (x, y, z) with velocity v.
inline std::string sphere(const Pair& p, int id, double x, double y, double z, double vx, double vz) {
    std::ostringstream d;
    d.precision(15);
    d << "create_atoms 1 single " << x << " " << y << " " << z << " units box\n"
      << "set atom " << id << " diameter " << 2 * p.radius << " density " << p.density << " vx " << vx
      << " vy 0 vz " << vz << "\n";
    return d.str();
}

/// Runs the deck in `dir` and returns its screen output (throws std::runtime_error naming the deck if
/// LIGGGHTS fails).
inline std::string run(const std::string& dir, const std::string& deck) {
    const std::string path = dir + "/deck";
    std::ofstream(path) << deck;
    ProcessPipe pipe({"liggghts", "-in", path, "-log", dir + "/log.liggghts"}, ProcessPipe::Mode::ReadStdout, true);
    const std::string out = pipe.readAll();
    const ExitStatus s = pipe.close();
    if (!s.ok()) throw std::runtime_error(describeExit("liggghts", s) + " on " + path + ":\n" + out.substr(out.size() > 2000 ? out.size() - 2000 : 0));
    return out;
}

/// Final velocity and spin of each sphere, from the deck's "RESULT i vx vy vz wx wy wz" lines.
struct Final {
    double vx = 0, vy = 0, vz = 0, wx = 0, wy = 0, wz = 0;
};
inline std::vector<Final> results(const std::string& screen, int n) {
    std::vector<Final> out(static_cast<size_t>(n));
    std::istringstream in(screen);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("RESULT ", 0) != 0) continue;
        int i = 0;
        Final f;
        if (std::sscanf(line.c_str(), "RESULT %d %lf %lf %lf %lf %lf %lf", &i, &f.vx, &f.vy, &f.vz, &f.wx, &f.wy, &f.wz) == 7 &&
            i >= 1 && i <= n)
            out[size_t(i - 1)] = f;
    }
    return out;
}

/// The deck lines that print RESULT for spheres 1..n after the last run.
inline std::string printResults(int n) {
    std::ostringstream d;
    for (int i = 1; i <= n; ++i)
        d << "print \"RESULT " << i << " $(vx[" << i << "]) $(vy[" << i << "]) $(vz[" << i << "]) $(omegax[" << i
          << "]) $(omegay[" << i << "]) $(omegaz[" << i << "])\"\n";
    return d.str();
}

/// One frame of a "dump custom N file id x z vz" (sorted by id): time step and per-atom values.
struct Frame {
    long long step = 0;
    std::vector<double> x, z, vz;  ///< per atom, id order
};
inline std::vector<Frame> readDump(const std::string& path) {
    std::ifstream in(path);
    std::vector<Frame> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
            out.emplace_back();
            std::getline(in, line);
            out.back().step = std::stoll(line);
        } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
            continue;
        } else if (!out.empty() && line.rfind("ITEM:", 0) != 0) {
            int id = 0;
            double x = 0, z = 0, vz = 0;
            if (std::sscanf(line.c_str(), "%d %lf %lf %lf", &id, &x, &z, &vz) == 4) {
                out.back().x.push_back(x);
                out.back().z.push_back(z);
                out.back().vz.push_back(vz);
            }
        }
    }
    return out;
}

}  // namespace rasp::test::liggghts
