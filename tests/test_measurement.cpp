// Measurement files and their CSV data (sandbox/diagnose/measurement.h): every malformed input is an error that
// names the file and the line/row, never a silent misfit.
#include <doctest/doctest.h>

#include <fstream>
#include <string>

#include "sandbox/core/errors.h"
#include "sandbox/diagnose/measurement.h"
#include "tests/temp_dir.h"

namespace {

rasp::Measurement dropKind() {
    rasp::Measurement m;
    m.kind = rasp::Measurement::Kind::DropTest;
    return m;
}

std::string errorOf(const std::string& csv, rasp::Measurement m = dropKind()) {
    try {
        rasp::parseMeasurementCsv(csv, "drops.csv", m);
    } catch (const rasp::InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("measurement CSV: valid drop data is read per drop in time order") {
    rasp::Measurement m = dropKind();
    rasp::parseMeasurementCsv("drop,t,x,z\n1,0,0,0.05\n1,0.001,0,0.04999\n2,0,0,0.03\n1,0.002,0,0.04998\n"
                              "2,0.001,0,0.02999\n2,0.002,0,0.02998\n",
                              "drops.csv", m);
    REQUIRE(m.series.size() == 2);
    CHECK(m.hasX);
    CHECK(m.series[0].id == "1");
    CHECK(m.series[0].t.size() == 3);
    CHECK(m.series[1].z[2] == doctest::Approx(0.02998));
    rasp::Measurement n = dropKind();
    rasp::parseMeasurementCsv("drop,t,z\n1,0,0.05\n1,0.001,0.0499\n1,0.002,0.0498\n", "d.csv", n);
    CHECK_FALSE(n.hasX);
}

TEST_CASE("measurement CSV: malformed data names file, line and row") {
    const std::string head = "drop,t,x,z\n";
    // missing column
    CHECK(errorOf("drop,t,x\n1,0,0\n").find("drops.csv:1: expected the header drop,t,x,z or drop,t,z") !=
          std::string::npos);
    // NaN
    const std::string nan = errorOf(head + "1,0,0,0.05\n1,0.001,0,nan\n1,0.002,0,0.04\n");
    CHECK(nan.find("drops.csv:3 (row 2), column z: expected a finite number, found 'nan'") != std::string::npos);
    // not a number
    CHECK(errorOf(head + "1,0,0,0.05\n1,0.001,0,abc\n").find("row 2), column z: expected a number") !=
          std::string::npos);
    // non-monotonic time in one drop
    const std::string mono = errorOf(head + "1,0,0,0.05\n1,0.002,0,0.049\n1,0.001,0,0.048\n");
    CHECK(mono.find("drops.csv:4 (row 3), column t: time must increase within drop '1'") != std::string::npos);
    // millimetres instead of metres
    const std::string mm = errorOf(head + "1,0,0,50.5\n1,0.001,0,50.4\n1,0.002,0,50.3\n");
    CHECK(mm.find("row 1), column z") != std::string::npos);
    CHECK(mm.find("millimetres?") != std::string::npos);
    // milliseconds instead of seconds
    const std::string ms = errorOf(head + "1,0,0,0.05\n1,1,0,0.049\n1,2000,0,0.048\n");
    CHECK(ms.find("row 3), column t") != std::string::npos);
    CHECK(ms.find("milliseconds?") != std::string::npos);
    // wrong field count
    CHECK(errorOf(head + "1,0,0\n").find("row 1): expected 4 fields") != std::string::npos);
    // too few samples
    CHECK(errorOf(head + "1,0,0,0.05\n1,0.001,0,0.049\n").find("drop '1' has 2 samples") != std::string::npos);
    // empty
    CHECK(errorOf("").find("empty file") != std::string::npos);
}

TEST_CASE("measurement CSV: incline angles and flow tracks") {
    rasp::Measurement inc;
    inc.kind = rasp::Measurement::Kind::Incline;
    rasp::parseMeasurementCsv("trial,angle_deg\n1,8.75\n2,8.80\n", "angles.csv", inc);
    REQUIRE(inc.angles.size() == 2);
    CHECK(inc.angles[1].second == doctest::Approx(8.80));
    rasp::Measurement bad = inc;
    bad.angles.clear();
    CHECK(errorOf("trial,angle_deg\n1,0.153\n1,95\n", bad).find("row 2), column angle_deg: expected an angle in (0, 90)") !=
          std::string::npos);
    rasp::Measurement fl;
    fl.kind = rasp::Measurement::Kind::FlowTracks;
    rasp::parseMeasurementCsv("track,t,x,y,z\n7,0,0,0,0\n7,0.001,0.001,0,0.001\n7,0.002,0.002,0,0.0019\n", "t.csv", fl);
    CHECK(fl.hasY);
    CHECK(fl.series.size() == 1);
}

TEST_CASE("measurement file: keys, kinds and paths are checked") {
    rasp::test::TempDir dir("measurement");
    {
        std::ofstream(dir / "d.csv") << "drop,t,z\n1,0,0.05\n1,0.001,0.0499\n1,0.002,0.0498\n";
        std::ofstream(dir / "s.yaml") << "x: 1\n";
    }
    auto err = [&](const std::string& yaml) {
        std::ofstream(dir / "m.yaml") << yaml;
        try {
            rasp::loadMeasurement(dir / "m.yaml");
        } catch (const rasp::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(err("kind: drop_test\nscene: s.yaml\ndata: d.csv\nnoise_m: 2.0e-5\n").empty());
    CHECK(err("kind: drop_tset\nscene: s.yaml\ndata: d.csv\n").find("did you mean 'drop_test'") != std::string::npos);
    CHECK(err("kind: drop_test\nscene: s.yaml\ndata: d.csv\nnoise: 1\n").find("unknown key 'noise'") != std::string::npos);
    CHECK(err("kind: drop_test\nscene: nope.yaml\ndata: d.csv\n").find("cannot find scene 'nope.yaml'") != std::string::npos);
    CHECK(err("kind: drop_test\nscene: s.yaml\ndata: missing.csv\n").find("cannot read data file") != std::string::npos);
    CHECK(err("kind: drop_test\nscene: s.yaml\ndata: d.csv\nnoise_m: 20\n").find("(millimetres?)") != std::string::npos);
}
