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
//   oblique_impact trial,incidence_deg + any of vt_ratio, vn_ratio, rebound_angle_deg,
//                contact_rebound_angle_deg, spin_rad_s (an empty field: not measured in that trial);
//                the measurement file adds impact_speed_m_s and noise: {column: σ} for each column
// Anything malformed is an InputError naming the file, the row (1-based data row) and its line: missing
// or unknown columns, a field that is not a finite number, time that does not increase within a
// series, and values whose size says the units are wrong (millimetres or milliseconds for m and s).
#include <map>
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

/// One trial of a per-trial kind (oblique_impact): a key column (incidence) and measured quantities.
struct MeasuredRow {
    std::string id;               ///< trial id as written
    double key = 0;               ///< the second column (incidence_deg)
    std::vector<double> values;   ///< one per Measurement::rowColumns; NaN = not measured in this trial
    int line = 0;                 ///< CSV line
};

struct Measurement {
    /// The shipped kinds' names, for code that builds a Measurement by hand. A kind is known by its
    /// name in the registry (diagnosis_kinds.cpp), which also says which CSV it reads.
    struct Kind {
        static constexpr const char* DropTest = "drop_test";
        static constexpr const char* Incline = "incline";
        static constexpr const char* FlowTracks = "flow_tracks";
        static constexpr const char* ObliqueImpact = "oblique_impact";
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
    /// Per-trial kinds (DataFormat::optionalColumns): the quantity columns of the header after the key
    /// column, and one row per trial.
    std::vector<std::string> rowColumns;
    std::vector<MeasuredRow> rows;
    /// oblique_impact: `impact_speed_m_s` (required there, an error elsewhere).
    std::optional<double> impactSpeed;
    /// Per-trial kinds: `noise: {column: σ}`, the 1σ uncertainty of each measured column in its unit.
    std::map<std::string, double> columnNoise;
};

/// Reads and validates a measurement file and its CSV. Throws InputError.
Measurement loadMeasurement(const std::string& path);

/// Parses CSV text of the kind m.kind, in one of its layouts (fileName is used in messages). Throws InputError.
void parseMeasurementCsv(const std::string& text, const std::string& fileName, Measurement& m);

}  // namespace rasp
