// make_measurement: synthetic drop-test data from the independent truth of tools/drop_truth.h, flight
// tracks (kind flow_tracks) from tools/flight_truth.h, or incline data from tools/incline_truth.h,
// for the example files in scenes/measurements/ (regenerate them with tools/make_measurements.sh).
//
//   make_measurement OUT.csv [--seed N] [--e E] [--yield-velocity VY] [--air-density RHO]
//                    [--drag-scale S] [--ax A] [--g G] [--fps F] [--noise SIGMA] [--heights h1,h2,...]
//   make_measurement OUT.csv --flow TRACKS [--seed N] [--air-density RHO] [--drag-scale S] [--ax A]
//                    [--magnus K] [--g G] [--fps F] [--noise SIGMA] [--samples MIN,MAX] [--3d 0|1]
//                    [--radius R] [--density RHO_P]
// Heights are of the sphere's centre above the plate at release [m]. Flow tracks: 0.5 mm ice spheres
// launched at 1–4 m/s (flight_truth.h), columns track,t,x,z (one camera's plane) or, with --3d 1,
// track,t,x,y,z.
//
//   make_measurement --incline angles|slide OUT.csv [--seed N] [--mu-s M] [--mu-k M] [--rolls 1 --mu-r M]
//                    [--cohesion KC --e-star E] [--start-deg D] [--masses m1,m2,...] [--noise-deg S]
//                    [--fps F] [--noise SIGMA] [--trials N]
// Incline data from the rigid-body truth of tools/incline_truth.h: one angle per mass in --masses
// (with a sled_mass_kg column when more than one distinct mass is given), or N slides at F fps.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tools/drop_truth.h"
#include "tools/flight_truth.h"
#include "tools/incline_truth.h"

namespace {
std::vector<double> numberList(const char* s) {
    std::vector<double> out;
    std::stringstream in(s);
    std::string x;
    while (std::getline(in, x, ',')) out.push_back(std::atof(x.c_str()));
    return out;
}

int inclineMain(int argc, char** argv) {
    const std::string mode = argv[2];
    if (mode != "angles" && mode != "slide") {
        std::fprintf(stderr, "make_measurement --incline: expected angles or slide, found '%s'\n", mode.c_str());
        return 2;
    }
    incline_truth::Truth T;
    uint64_t seed = 1;
    std::vector<double> masses;
    double noiseDeg = 0.1, fps = 250, noise = 1e-5;
    int trials = 6;
    for (int a = 4; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        const double v = std::atof(argv[a + 1]);
        if (k == "--seed") seed = std::strtoull(argv[a + 1], nullptr, 10);
        else if (k == "--mu-s") T.muS = v;
        else if (k == "--mu-k") T.muK = v;
        else if (k == "--mu-r") T.muR = v;
        else if (k == "--rolls") T.rolls = v != 0;
        else if (k == "--cohesion") T.cohesion = v;
        else if (k == "--e-star") T.eStar = v;
        else if (k == "--start-deg") T.startDeg = v;
        else if (k == "--masses") masses = numberList(argv[a + 1]);
        else if (k == "--noise-deg") noiseDeg = v;
        else if (k == "--fps") fps = v;
        else if (k == "--noise") noise = v;
        else if (k == "--trials") trials = std::atoi(argv[a + 1]);
        else {
            std::fprintf(stderr, "make_measurement: unknown option '%s'\n", k.c_str());
            return 2;
        }
    }
    if (T.rolls) T.contacts = 1;
    if (masses.empty()) {
        std::fprintf(stderr, "make_measurement --incline: give --masses (the body mass of each trial [kg])\n");
        return 2;
    }
    std::ofstream f(argv[3]);
    if (mode == "angles") {
        bool several = false;
        for (double m : masses) several = several || m != masses[0];
        f << incline_truth::angleCsv(T, masses, several, noiseDeg, seed);
    } else {
        f << incline_truth::slideCsv(T, masses[0], trials, fps, noise, 0.2, 0.4, 0.05, seed);
    }
    return f ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc >= 4 && std::string(argv[1]) == "--incline") return inclineMain(argc, argv);
    if (argc < 2) {
        std::fprintf(stderr, "usage: make_measurement OUT.csv [--seed N] [--e E] [--yield-velocity VY] "
                             "[--air-density RHO] [--drag-scale S] [--ax A] [--g G] [--fps F] [--noise SIGMA] "
                             "[--heights h1,h2,...]\n"
                             "       make_measurement OUT.csv --flow TRACKS [--seed N] [--air-density RHO] "
                             "[--drag-scale S] [--ax A] [--magnus K] [--g G] [--fps F] [--noise SIGMA] "
                             "[--samples MIN,MAX] [--3d 0|1] [--radius R] [--density RHO_P]\n");
        return 2;
    }
    rasp::truth::DropTruth p;
    rasp::truth::Camera cam;
    uint64_t seed = 1;
    rasp::truth::FlightTruth fp;
    rasp::truth::FlowCamera fc;
    bool flow = false;
    std::vector<double> heights = {0.0305, 0.0405, 0.0505, 0.0605, 0.0705, 0.0805, 0.0905, 0.1005};
    for (int a = 2; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        const double v = std::atof(argv[a + 1]);
        if (k == "--seed") seed = std::strtoull(argv[a + 1], nullptr, 10);
        else if (k == "--flow") { flow = true; fc.tracks = std::atoi(argv[a + 1]); }
        else if (k == "--magnus") fp.magnus = v;
        else if (k == "--3d") fc.threeD = v != 0;
        else if (k == "--radius") fp.radius = v;
        else if (k == "--density") fp.density = v;
        else if (k == "--samples") {
            const std::string x = argv[a + 1];
            fc.minSamples = std::atoi(x.c_str());
            fc.maxSamples = std::atoi(x.substr(x.find(',') + 1).c_str());
        }
        else if (k == "--e") p.restitution = v;
        else if (k == "--yield-velocity") p.yieldVelocity = v;
        else if (k == "--air-density") p.fluidDensity = v;
        else if (k == "--drag-scale") p.dragScale = v;
        else if (k == "--ax") p.extraAx = v;
        else if (k == "--g") p.g = v;
        else if (k == "--fps") cam.fps = v;
        else if (k == "--noise") cam.noise = v;
        else if (k == "--heights") heights = numberList(argv[a + 1]);
        else {
            std::fprintf(stderr, "make_measurement: unknown option '%s'\n", k.c_str());
            return 2;
        }
    }
    std::ofstream f(argv[1]);
    if (flow) {
        fp.fluidDensity = p.fluidDensity;
        fp.dragScale = p.dragScale;
        fp.extra[0] = p.extraAx;
        fp.g = p.g;
        fc.fps = cam.fps;
        fc.noise = cam.noise;
        f << rasp::truth::flowCsv(fp, fc, seed);
    } else {
        f << rasp::truth::dropCsv(p, heights, cam, seed);
    }
    return f ? 0 : 1;
}
