#pragma once
// Measured data for `sandbox diagnose` (docs/diagnose.md): a measurement file (YAML) names the kind of
// experiment, the baseline scene and a CSV of the data.
//
//   kind: drop_test            # a registered kind: drop_test | incline | flow_tracks
//   scene: scenes/drop_test.yaml
//   data: drops.csv            # relative to this file
//   noise_m: 2.0e-5            # optional: tracker position uncertainty, 1 sigma [m]
//
// CSV columns (header required, SI units, world frame, z up):
//   drop_test    drop,t,x,z (x optional)       one released-from-rest particle per drop id
//   incline      trial,angle_deg[,sled_mass_kg] incipient-motion angles (optionally per-trial body
//                                              mass), or trial,t,s (sliding distance; docs/diagnose.md)
//   flow_tracks  track,t,x,y,z or track,t,x,z  flight segments of particles
// Anything malformed is an InputError naming the file, the row (1-based data row) and its line: missing
// or unknown columns, a field that is not a finite number, time that does not increase within a
// series, and values whose size says the units are wrong (millimetres or milliseconds for m and s).
#include <optional>
#include <string>
#include <vector>

namespace rasp {

/// One drop / track / sliding trial: samples in time order.
struct MeasuredSeries {
    std::string id;            ///< drop, track or trial id as written
    std::vector<double> t;     ///< time [s], strictly increasing
    std::vector<double> x, y, z;  ///< position [m] (z: sliding distance s for incline t,s data)
    std::vector<int> line;     ///< CSV line of each sample (for messages)
};

struct Measurement {
    /// The shipped kinds' names, for code that builds a Measurement by hand. A kind is known by its
    /// name in the registry (diagnosis_kinds.cpp), which also says which CSV it reads.
    struct Kind {
        static constexpr const char* DropTest = "drop_test";
        static constexpr const char* Incline = "incline";
        static constexpr const char* FlowTracks = "flow_tracks";
    };
    std::string kind = Kind::DropTest;  ///< a registered kind's name
    std::string file;          ///< measurement YAML path
    std::string scenePath;     ///< resolved baseline scene path
    std::string dataPath;      ///< resolved CSV path
    std::optional<double> noise;  ///< tracker noise σ [m] if stated
    std::optional<double> noiseDeg;  ///< incline: angle uncertainty σ [deg] per trial if stated
    bool hasX = false, hasY = false;  ///< which position columns the CSV has (z always, except angles)
    std::vector<MeasuredSeries> series;  ///< drops, tracks or sliding trials, in order of first appearance
    /// incline with trial,angle_deg: one incipient-motion angle per row [deg].
    std::vector<std::pair<std::string, double>> angles;
    /// incline with trial,angle_deg,sled_mass_kg: the body mass of each angle row [kg] (else empty).
    std::vector<double> angleMass;
    /// incline angles: the CSV line of each angle row (for messages).
    std::vector<int> angleLine;
};

/// Reads and validates a measurement file and its CSV. Throws InputError.
Measurement loadMeasurement(const std::string& path);

/// Parses CSV text of the kind m.kind, in one of its layouts (fileName is used in messages). Throws InputError.
void parseMeasurementCsv(const std::string& text, const std::string& fileName, Measurement& m);

}  // namespace rasp
