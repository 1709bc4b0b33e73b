// make_measurement: synthetic drop-test data from the independent truth of tools/drop_truth.h, or flight
// tracks (kind flow_tracks) from tools/flight_truth.h, for the example files in scenes/measurements/
// (regenerate them with tools/make_measurements.sh).
//
//   make_measurement OUT.csv [--seed N] [--e E] [--yield-velocity VY] [--air-density RHO]
//                    [--drag-scale S] [--ax A] [--g G] [--fps F] [--noise SIGMA] [--heights h1,h2,...]
//   make_measurement OUT.csv --flow TRACKS [--seed N] [--air-density RHO] [--drag-scale S] [--ax A]
//                    [--magnus K] [--g G] [--fps F] [--noise SIGMA] [--samples MIN,MAX] [--3d 0|1]
//                    [--radius R] [--density RHO_P]
// Heights are of the sphere's centre above the plate at release [m]. Flow tracks: 0.5 mm ice spheres
// launched at 1–4 m/s (flight_truth.h), columns track,t,x,z (one camera's plane) or, with --3d 1,
// track,t,x,y,z.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tools/drop_truth.h"
#include "tools/flight_truth.h"

int main(int argc, char** argv) {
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
        else if (k == "--heights") {
            heights.clear();
            std::stringstream s(argv[a + 1]);
            std::string x;
            while (std::getline(s, x, ',')) heights.push_back(std::atof(x.c_str()));
        } else {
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
