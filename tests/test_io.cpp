// Output plumbing: atomic files, line logs, JSON, VTK XML and PVD series.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "tests/temp_dir.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/json.h"
#include "sandbox/output/vtk_writer.h"

using namespace rasp;
namespace fs = std::filesystem;

namespace {

/// Directories carry the file's tag: rasp_test_io_TAG_PID.
struct TempDir : rasp::test::TempDir {
    explicit TempDir(const char* tag) : rasp::test::TempDir(std::string("io_") + tag) {}
};

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool hasTempFiles(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
    return false;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Independent of the writer's encoder: decodes by table lookup, checks padding.
std::vector<unsigned char> base64Decode(const std::string& s) {
    auto val = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    REQUIRE(s.size() % 4 == 0);
    std::vector<unsigned char> out;
    for (size_t i = 0; i < s.size(); i += 4) {
        int a = val(s[i]), b = val(s[i + 1]);
        REQUIRE(a >= 0);
        REQUIRE(b >= 0);
        out.push_back(static_cast<unsigned char>((a << 2) | (b >> 4)));
        if (s[i + 2] == '=') { REQUIRE(i + 4 == s.size()); break; }
        int c = val(s[i + 2]);
        REQUIRE(c >= 0);
        out.push_back(static_cast<unsigned char>(((b & 15) << 4) | (c >> 2)));
        if (s[i + 3] == '=') { REQUIRE(i + 4 == s.size()); break; }
        int d = val(s[i + 3]);
        REQUIRE(d >= 0);
        out.push_back(static_cast<unsigned char>(((c & 3) << 6) | d));
    }
    return out;
}

/// Payload of the <DataArray Name="name"> in an inline-binary VTK file, after checking that the UInt64
/// header equals the number of bytes that follow.
template <class T>
std::vector<T> dataArray(const std::string& xml, const std::string& name) {
    size_t at = xml.find("Name=\"" + name + "\"");
    REQUIRE_MESSAGE(at != std::string::npos, "array " << name);
    size_t open = xml.rfind("<DataArray ", at), gt = xml.find('>', at), end = xml.find("</DataArray>", at);
    REQUIRE(open != std::string::npos);
    REQUIRE(xml.substr(open, gt - open).find("format=\"binary\"") != std::string::npos);
    REQUIRE(end != std::string::npos);
    std::vector<unsigned char> bytes = base64Decode(xml.substr(gt + 1, end - gt - 1));
    REQUIRE(bytes.size() >= 8);
    uint64_t header;
    std::memcpy(&header, bytes.data(), 8);
    REQUIRE(header == bytes.size() - 8);
    REQUIRE(header % sizeof(T) == 0);
    std::vector<T> v(header / sizeof(T));
    if (header) std::memcpy(v.data(), bytes.data() + 8, header);
    return v;
}

/// Minimal well-formedness check: a prolog, balanced and properly nested elements, quoted attributes,
/// no stray '<' or '&' in text.
void checkWellFormedXml(const std::string& xml) {
    REQUIRE(xml.rfind("<?xml", 0) == 0);
    std::vector<std::string> stack;
    size_t i = xml.find("?>") + 2;
    int roots = 0;
    while (i < xml.size()) {
        size_t lt = xml.find('<', i);
        std::string text = xml.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
        CHECK(text.find('&') == std::string::npos);
        if (stack.empty()) CHECK(text.find_first_not_of(" \n") == std::string::npos);
        if (lt == std::string::npos) break;
        size_t gt = xml.find('>', lt);
        REQUIRE(gt != std::string::npos);
        std::string tag = xml.substr(lt + 1, gt - lt - 1);
        CHECK(tag.find('<') == std::string::npos);
        CHECK(std::count(tag.begin(), tag.end(), '"') % 2 == 0);
        if (tag[0] == '/') {
            REQUIRE(!stack.empty());
            CHECK(stack.back() == tag.substr(1));
            stack.pop_back();
        } else {
            std::string name = tag.substr(0, tag.find_first_of(" /"));
            if (stack.empty()) ++roots;
            if (tag.back() != '/') stack.push_back(name);
        }
        i = gt + 1;
    }
    CHECK(stack.empty());
    CHECK(roots == 1);
}

}  // namespace

// ---------------------------------------------------------------- atomic files

TEST_CASE("io: writeFileAtomic replaces content and leaves no temporary file") {
    TempDir t("atomic");
    const std::string p = t / "a.txt";
    writeFileAtomic(p, "first version, longer than the second\n");
    CHECK(readFile(p) == "first version, longer than the second\n");
    writeFileAtomic(p, std::string("second\0binary", 13), /*durable=*/true);
    CHECK(readFile(p) == std::string("second\0binary", 13));
    writeFileAtomic(p, "");
    CHECK(readFile(p).empty());
    CHECK(fs::exists(p));
    CHECK_FALSE(hasTempFiles(t.dir));

    // A failure names the path and leaves nothing behind.
    const std::string bad = t / "missing_dir/b.txt";
    try {
        writeFileAtomic(bad, "x");
        FAIL("expected an exception");
    } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()).find(bad) != std::string::npos);
        CHECK(std::string(e.what()).find("No such file") != std::string::npos);
    }
    CHECK_FALSE(hasTempFiles(t.dir));
}

TEST_CASE("io: AtomicOfstream writes only on commit") {
    TempDir t("ofstream");
    const std::string p = t / "s.txt";
    writeFileAtomic(p, "old");
    {
        AtomicOfstream out(p);
        out << "new " << 42;
        // destroyed without commit: e.g. an exception while formatting
    }
    CHECK(readFile(p) == "old");
    {
        AtomicOfstream out(p);
        out << "new " << 42;
        out.commit();
    }
    CHECK(readFile(p) == "new 42");
    CHECK_FALSE(hasTempFiles(t.dir));
}

TEST_CASE("io: ensureDirectory creates nested directories and names the path on failure") {
    TempDir t("mkdir");
    const std::string d = t / "a/b/c";
    ensureDirectory(d);
    CHECK(fs::is_directory(d));
    ensureDirectory(d);  // existing is fine
    writeFileAtomic(t / "file", "x");
    CHECK_THROWS_WITH_AS(ensureDirectory(t / "file"), doctest::Contains((t / "file").c_str()), std::runtime_error);
    CHECK_THROWS_WITH_AS(ensureDirectory(t / "file/sub"), doctest::Contains((t / "file/sub").c_str()), std::runtime_error);
}

TEST_CASE("io: LineAppender writes complete lines and repairs a torn tail on resume") {
    TempDir t("lines");
    const std::string p = t / "tool_loads.csv";
    const std::string header = "time,fx,fy,fz";
    {
        LineAppender log(p, header, /*truncate=*/true);
        log.appendLine("0,1,2,3");
        log.appendLine("1,4,5,6\n");  // a trailing newline is not doubled
        CHECK(readFile(p) == "time,fx,fy,fz\n0,1,2,3\n1,4,5,6\n");  // visible without flush or close
        CHECK_THROWS_AS(log.appendLine("2,7\n8,9"), std::invalid_argument);
        CHECK(readFile(p) == "time,fx,fy,fz\n0,1,2,3\n1,4,5,6\n");
    }
    // Simulate a crash in the middle of a line.
    { std::ofstream(p, std::ios::app) << "2,7,8"; }
    {
        LineAppender log;
        log.open(p, header, /*truncate=*/false);
        CHECK(readFile(p) == "time,fx,fy,fz\n0,1,2,3\n1,4,5,6\n");
        log.appendLine("2,7,8,9");
    }
    CHECK(readFile(p) == "time,fx,fy,fz\n0,1,2,3\n1,4,5,6\n2,7,8,9\n");

    // truncate=true starts over; a missing file in append mode gets the header.
    { LineAppender log(p, header, true); }
    CHECK(readFile(p) == "time,fx,fy,fz\n");
    const std::string q = t / "new.csv";
    { LineAppender log(q, header, false); log.appendLine("0,0,0,0"); }
    CHECK(readFile(q) == "time,fx,fy,fz\n0,0,0,0\n");

    // Resuming with other columns must not silently mix tables.
    CHECK_THROWS_WITH_AS(LineAppender(q, "time,fx", false), doctest::Contains(q.c_str()), std::runtime_error);
    // Only a torn header: start over.
    { std::ofstream(q, std::ios::trunc) << "time,f"; }
    { LineAppender log(q, header, false); }
    CHECK(readFile(q) == "time,fx,fy,fz\n");
    CHECK_FALSE(hasTempFiles(t.dir));
}

// ---------------------------------------------------------------- JSON

// JSON is nlohmann's (sandbox/core/json.h); these tests hold the contract of the files we write with it.
TEST_CASE("io: Json files keep key order, integers, and doubles bit-exactly; NaN and inf become null") {
    std::vector<double> values = {0.0, -0.0, 0.1, 1.0 / 3.0, 1e-6, 2.5e-5, 123456789.123456789, 1e300,
                                  -1e-300, DBL_MAX, DBL_MIN, 5e-324 /*denormal*/, 9007199254740993.0,
                                  3.0, -7.0, 1e22, 6.02214076e23};
    std::mt19937_64 rng(12345);
    for (int i = 0; i < 2000; ++i) {
        uint64_t bits = rng();
        double d;
        std::memcpy(&d, &bits, sizeof d);
        if (std::isfinite(d)) values.push_back(d);
    }
    Json j = Json::object();
    j["z_first"] = 1;
    j["steps"] = int64_t(INT64_MAX);
    j["nan"] = std::nan("");
    j["inf"] = -std::numeric_limits<double>::infinity();
    j["name"] = "bucket \"B2\"\\ \n\t \x01 Ωμ";
    j["values"] = Json::array();
    for (double d : values) j["values"].push_back(d);
    TempDir t("jsonfile");
    const std::string p = t / "summary.json";
    writeFileAtomic(p, dumpJson(j) + "\n");
    const Json back = readJsonFile(p);
    CHECK(back.begin().key() == "z_first");  // written order, not sorted
    CHECK(back["steps"].is_number_integer());
    CHECK(back["steps"].get<int64_t>() == INT64_MAX);
    CHECK(back["nan"].is_null());
    CHECK(back["inf"].is_null());
    CHECK(back["name"] == j["name"]);
    REQUIRE(back["values"].size() == values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        CHECK(back["values"][i].is_number_float());
        CHECK_MESSAGE(sameBits(back["values"][i].get<double>(), values[i]), "value " << i);
    }
    CHECK(Json(3.0).dump() == "3.0");  // a double stays a double when read back
}

TEST_CASE("io: readJsonFile names the file, the line and the column of a syntax error") {
    TempDir t("jsonfile");
    const std::string p = t / "metrics.json";
    writeFileAtomic(p, "{\n  \"a\": [1, 2,, 3]\n}\n");
    CHECK_THROWS_WITH_AS(readJsonFile(p), doctest::Contains((p + ": invalid JSON at line 2, column 14").c_str()),
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(readJsonFile(t / "none.json"), doctest::Contains(("cannot read '" + (t / "none.json")).c_str()),
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(parseJson("[1] x", "--data"), doctest::Contains("--data: invalid JSON at line 1"),
                         std::runtime_error);
}

TEST_CASE("io: findMember neither inserts nor throws") {
    const Json j = parseJson("{\"a\": {\"b\": 2}, \"list\": [1]}", "test");
    REQUIRE(findMember(j, "a") != nullptr);
    CHECK((*findMember(j, "a"))["b"] == 2);
    CHECK(findMember(j, "missing") == nullptr);
    CHECK(findMember(j["list"], "a") == nullptr);  // not an object
    CHECK(j.size() == 2);
}

// ---------------------------------------------------------------- VTK

TEST_CASE("io: particle .vtp is well-formed and its binary arrays decode to the exact values") {
    TempDir t("vtp");
    ParticleSnapshot p;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const size_t n = 7;  // sizes that exercise every base64 padding case across the arrays
    for (size_t i = 0; i < n; ++i) {
        p.position.emplace_back(u(rng), u(rng), u(rng));
        p.velocity.emplace_back(u(rng), u(rng), u(rng));
        p.angularVelocity.emplace_back(u(rng), 1e-300, -0.0);
        p.radius.push_back(1e-3 * (1 + u(rng)));
        p.id.push_back(int64_t(1) << 40 | int64_t(i));
    }
    p.extraScalars.push_back({"coordination <n>", std::vector<double>(n, 4.0)});
    p.time = 0.1 + 0.2;
    const std::string path = t / "particles_0001.vtp";
    writeParticlesVtp(path, p);
    CHECK_FALSE(hasTempFiles(t.dir));

    const std::string xml = readFile(path);
    checkWellFormedXml(xml);
    CHECK(xml.find("type=\"PolyData\"") != std::string::npos);
    CHECK(xml.find("header_type=\"UInt64\"") != std::string::npos);
    CHECK(xml.find("NumberOfPoints=\"7\" NumberOfVerts=\"7\"") != std::string::npos);
    CHECK(xml.find("Name=\"coordination &lt;n&gt;\"") != std::string::npos);

    auto pts = dataArray<double>(xml, "Points");
    auto vel = dataArray<double>(xml, "velocity");
    auto omega = dataArray<double>(xml, "angular_velocity");
    auto radius = dataArray<double>(xml, "radius");
    auto speed = dataArray<double>(xml, "speed");
    auto id = dataArray<int64_t>(xml, "id");
    auto conn = dataArray<int64_t>(xml, "connectivity");
    auto offs = dataArray<int64_t>(xml, "offsets");
    auto time = dataArray<double>(xml, "TimeValue");
    REQUIRE(pts.size() == 3 * n);
    REQUIRE(vel.size() == 3 * n);
    REQUIRE(omega.size() == 3 * n);
    REQUIRE(radius.size() == n);
    REQUIRE(speed.size() == n);
    REQUIRE(id.size() == n);
    REQUIRE(conn.size() == n);
    REQUIRE(offs.size() == n);
    REQUIRE(time.size() == 1);
    CHECK(sameBits(time[0], 0.1 + 0.2));
    for (size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
            CHECK(sameBits(pts[3 * i + k], p.position[i][k]));
            CHECK(sameBits(vel[3 * i + k], p.velocity[i][k]));
            CHECK(sameBits(omega[3 * i + k], p.angularVelocity[i][k]));
        }
        CHECK(sameBits(radius[i], p.radius[i]));
        CHECK(sameBits(speed[i], p.velocity[i].norm()));
        CHECK(id[i] == p.id[i]);
        CHECK(conn[i] == int64_t(i));
        CHECK(offs[i] == int64_t(i + 1));
    }

    // Optional arrays may be left out; an empty snapshot is still a valid file.
    ParticleSnapshot minimal;
    minimal.position = p.position;
    writeParticlesVtp(t / "minimal.vtp", minimal);
    const std::string m = readFile(t / "minimal.vtp");
    checkWellFormedXml(m);
    CHECK(m.find("velocity") == std::string::npos);
    CHECK(m.find("TimeValue") == std::string::npos);
    writeParticlesVtp(t / "empty.vtp", ParticleSnapshot{});
    checkWellFormedXml(readFile(t / "empty.vtp"));
    CHECK(dataArray<double>(readFile(t / "empty.vtp"), "Points").empty());

    // Mismatched sizes are refused before anything is written.
    ParticleSnapshot wrong = p;
    wrong.radius.pop_back();
    CHECK_THROWS_AS(writeParticlesVtp(t / "wrong.vtp", wrong), std::invalid_argument);
    CHECK_FALSE(fs::exists(t / "wrong.vtp"));
}

TEST_CASE("io: mesh .vtp has polys, surface velocity and cell data") {
    TempDir t("mesh");
    MeshSnapshot m;
    m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    m.velocity = rigidSurfaceVelocity(m.vertices, Vec3(1, 0, 0), Vec3(0, 0, 2), Vec3(0, 0, 0));
    CHECK(m.velocity[2].isApprox(Vec3(1 - 2, 0, 0)));  // v + ω × r = (1,0,0) + (0,0,2)×(0,1,0)
    m.cellScalars.push_back({"pressure", {1, 2, 3, 4}});
    m.pointScalars.push_back({"wear", {0, 0.5, 0, 0}});
    const std::string path = t / "tool_0001.vtp";
    writeMeshVtp(path, m);
    const std::string xml = readFile(path);
    checkWellFormedXml(xml);
    CHECK(xml.find("NumberOfPoints=\"4\"") != std::string::npos);
    CHECK(xml.find("NumberOfPolys=\"4\"") != std::string::npos);
    auto conn = dataArray<int64_t>(xml, "connectivity");
    auto offs = dataArray<int64_t>(xml, "offsets");
    CHECK(conn == std::vector<int64_t>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
    CHECK(offs == std::vector<int64_t>{3, 6, 9, 12});
    CHECK(dataArray<double>(xml, "pressure") == std::vector<double>{1, 2, 3, 4});
    CHECK(dataArray<double>(xml, "wear") == std::vector<double>{0, 0.5, 0, 0});
    auto vel = dataArray<double>(xml, "velocity");
    REQUIRE(vel.size() == 12);
    CHECK(vel[6] == -1.0);

    MeshSnapshot bad = m;
    bad.triangles.push_back({0, 1, 4});
    bad.cellScalars.clear();
    CHECK_THROWS_WITH_AS(writeMeshVtp(t / "bad.vtp", bad), doctest::Contains("vertex index 4"), std::invalid_argument);
    bad = m;
    bad.cellScalars[0].second.pop_back();
    CHECK_THROWS_AS(writeMeshVtp(t / "bad.vtp", bad), std::invalid_argument);
    CHECK_FALSE(fs::exists(t / "bad.vtp"));
}

TEST_CASE("io: PvdCollection writes, loads back exactly and truncates at a resume time") {
    TempDir t("pvd");
    const std::string path = t / "particles.pvd";
    CHECK(PvdCollection::load(path).entries().empty());  // no series yet

    PvdCollection pvd(path);
    const double dt = 0.1;
    for (int i = 0; i <= 5; ++i) {
        pvd.add(i * dt, "particles/particles_" + std::to_string(i) + ".vtp");
        pvd.add(i * dt, "tool/tool_" + std::to_string(i) + ".vtp", 1);
    }
    pvd.add(0.0, "odd name & <x>.vtp", 2);
    pvd.write();
    CHECK_FALSE(hasTempFiles(t.dir));
    const std::string xml = readFile(path);
    checkWellFormedXml(xml);
    CHECK(xml.find("type=\"Collection\"") != std::string::npos);

    PvdCollection back = PvdCollection::load(path);
    REQUIRE(back.entries().size() == 13);
    for (size_t k = 0; k < 13; ++k) {
        CHECK(sameBits(back.entries()[k].time, pvd.entries()[k].time));
        CHECK(back.entries()[k].file == pvd.entries()[k].file);
        CHECK(back.entries()[k].part == pvd.entries()[k].part);
    }
    CHECK(back.entries().back().file == "odd name & <x>.vtp");

    // --resume from a checkpoint at t = 3 dt: later outputs go, the one at 3 dt stays and is rewritten.
    back.dropAfter(3 * dt);
    CHECK(back.entries().size() == 9);
    back.add(3 * dt, "particles/particles_3b.vtp");
    back.add(4 * dt, "particles/particles_4b.vtp");
    back.write();
    PvdCollection again = PvdCollection::load(path);
    REQUIRE(again.entries().size() == 10);
    CHECK(again.entries()[6].file == "particles/particles_3b.vtp");
    CHECK(again.entries().back().file == "particles/particles_4b.vtp");
    CHECK(sameBits(again.entries().back().time, 4 * dt));

    writeFileAtomic(path, "<VTKFile><Collection><DataSet timestep=\"abc\" file=\"x.vtp\"/></Collection></VTKFile>");
    CHECK_THROWS_WITH_AS(PvdCollection::load(path), doctest::Contains("abc"), std::runtime_error);
    writeFileAtomic(path, "not xml");
    CHECK_THROWS_WITH_AS(PvdCollection::load(path), doctest::Contains(path.c_str()), std::runtime_error);
}
