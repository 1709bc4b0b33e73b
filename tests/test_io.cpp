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
#include "sandbox/core/json_writer.h"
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

TEST_CASE("io: Json builds, dumps and parses back equal") {
    Json j = Json::object();
    j["dt"] = 1e-6;
    j["steps"] = 1000000;
    j["seed"] = uint64_t(18446744073709551615ull);  // > INT64_MAX: kept as double
    j["big"] = int64_t(INT64_MIN);
    j["ok"] = true;
    j["nothing"] = nullptr;
    j["tool"]["name"] = "bucket \"B2\"\\ \n\t\r\b\f \x01\x1f end";
    j["tool"]["unicode"] = "Ωμ 😀 ü";
    j["list"].push_back(3);
    j["list"].push_back(2.5);
    j["list"].push_back("x");
    j["list"].push_back(Json::array({1, Json::object()}));
    j["gravity"] = Json::array({0.0, 0.0, -9.81});
    j["empty_array"] = Json::array();
    j["empty_object"] = Json::object();
    j["nan"] = std::nan("");
    j["inf"] = -std::numeric_limits<double>::infinity();

    CHECK(j.size() == 13);
    CHECK(j["list"][0].asInt() == 3);
    CHECK(j["list"].size() == 4);
    CHECK(j.at("tool").at("name").asString().find('"') != std::string::npos);

    for (int indent : {2, 4, 0}) {
        const std::string text = j.dump(indent);
        Json back = Json::parse(text);
        CHECK(back["nan"].isNull());
        CHECK(back["inf"].isNull());
        Json expected = j;
        expected["nan"] = nullptr;
        expected["inf"] = nullptr;
        CHECK(back == expected);
        CHECK(back.dump(indent) == text);  // stable
        CHECK(back["tool"]["unicode"].asString() == "Ωμ 😀 ü");
        CHECK(back["big"].asInt() == INT64_MIN);
        CHECK(back["big"].type() == Json::Type::Int);
        CHECK(back["dt"].type() == Json::Type::Double);
        CHECK(back["gravity"][0].type() == Json::Type::Double);  // 0.0 stays a double
        CHECK(back["seed"].asDouble() == 18446744073709551615.0);
    }
    CHECK(j.dump(0).find('\n') == std::string::npos);
    // Unicode passes through as UTF-8 bytes, not \u escapes; control characters are escaped.
    CHECK(j.dump().find("Ωμ 😀 ü") != std::string::npos);
    CHECK(j.dump().find("\\u0001\\u001f") != std::string::npos);

    // Member order is kept as written.
    Json small = Json::object();
    small["b"] = 1;
    small["a"] = Json::array({1.5, 2});
    small["c"]["d"] = "e";
    CHECK(small.dump() == "{\n  \"b\": 1,\n  \"a\": [1.5, 2],\n  \"c\": {\n    \"d\": \"e\"\n  }\n}");
    CHECK(small.dump(-1) == "{\"b\":1,\"a\":[1.5,2],\"c\":{\"d\":\"e\"}}");
}

TEST_CASE("io: Json assignment from its own members is safe") {
    static_assert(std::is_nothrow_move_constructible_v<Json>, "vector<Json> must move, not copy");
    Json j = Json::object();
    j["b"]["deep"] = Json::array({1, 2, 3});
    for (int i = 0; i < 100; ++i) j["k" + std::to_string(i)] = i;
    j["a"] = j["b"];  // j["b"] is evaluated first; inserting "a" must not invalidate it
    CHECK(j["a"] == j["b"]);
    Json node = j;
    node = node["b"];  // drill down into a subtree of itself
    CHECK(node.at("deep").size() == 3);
    node = std::move(node["deep"]);
    CHECK(node.dump(-1) == "[1,2,3]");
    node = node[1];
    CHECK(node.asInt() == 2);
}

TEST_CASE("io: Json doubles round-trip bit-exactly") {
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
    Json arr = Json::array();
    for (double d : values) arr.push_back(d);
    Json back = Json::parse(arr.dump());
    REQUIRE(back.size() == values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        CHECK(back[i].type() == Json::Type::Double);
        CHECK_MESSAGE(sameBits(back[i].asDouble(), values[i]), "value " << i << ": " << arr[i].dump());
    }
    CHECK(Json(3.0).dump() == "3.0");
    CHECK(Json(1e-6).dump() == "1e-06");
    CHECK(Json(0.1).dump() == "0.1");
}

TEST_CASE("io: Json parser accepts the full grammar") {
    Json j = Json::parse(" \r\n\t{\"a\" : [ 1 , -0 , 2.5E+3 , -1e-2 , 0.5 ] , \"b\":{}, \"c\":[],"
                         "\"s\":\"\\\"\\\\\\/\\b\\f\\n\\r\\t\\u00e9\\u20AC\\ud83d\\ude00\","
                         "\"t\":true,\"f\":false,\"n\":null, \"a\": \"dup\"} \n");
    CHECK(j["a"].asString() == "dup");  // duplicate keys: last wins
    CHECK(j["s"].asString() == "\"\\/\b\f\n\r\t\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
    CHECK(j["t"].asBool());
    CHECK_FALSE(j["f"].asBool());
    CHECK(j["n"].isNull());
    CHECK(j["b"].isObject());
    CHECK(j["c"].isArray());
    CHECK(j.size() == 7);

    Json nums = Json::parse("[1, -0, 2.5E+3, -1e-2, 123456789012345678901234567890, 9223372036854775807]");
    CHECK(nums[0].type() == Json::Type::Int);
    CHECK(nums[2].asDouble() == 2500.0);
    CHECK(nums[3].asDouble() == -0.01);
    CHECK(nums[4].type() == Json::Type::Double);  // beyond int64
    CHECK(nums[5].asInt() == INT64_MAX);
    CHECK(Json::parse("\"raw UTF-8 Ω\"").asString() == "raw UTF-8 Ω");
    CHECK(Json::parse("42").asInt() == 42);
    CHECK(Json::parse("[[[[]]]]").dump(-1) == "[[[[]]]]");
    CHECK(Json::parse("3") == Json(3.0));
    CHECK(Json::parse("{\"x\":1,\"y\":2}") == Json::parse("{\"y\":2,\"x\":1.0}"));
    CHECK(Json::parse("[1,2]") != Json::parse("[2,1]"));
}

TEST_CASE("io: Json parser rejects malformed text with an offset") {
    const char* bad[] = {"", "   ", "[1,]", "{\"a\":1,}", "01", "1.", ".5", "-", "1e", "+1", "[1 2]",
                         "{\"a\" 1}", "{a:1}", "\"abc", "\"a\\x\"", "\"\\u12\"", "\"\\ud800\"",
                         "\"\\ude00\"", "\"\\ud800\\u0041\"", "tru", "nul", "[1] x", "{\"a\":1}}",
                         "\"tab\there\"", "NaN", "Infinity", "1e999", "'a'"};
    for (const char* text : bad) {
        CAPTURE(text);
        CHECK_THROWS_AS(Json::parse(text), JsonParseError);
    }
    try {
        Json::parse("{\n  \"a\": [1, 2,, 3]\n}");
        FAIL("expected an exception");
    } catch (const JsonParseError& e) {
        CHECK(e.offset == 15);
        CHECK(std::string(e.what()).find("offset 15 (line 2, column 14)") != std::string::npos);
    }
    // Deep nesting is an error, not a stack overflow.
    CHECK_THROWS_AS(Json::parse(std::string(100000, '[')), JsonParseError);

    // Type errors say what was expected.
    Json j = Json::parse("{\"a\":\"s\"}");
    CHECK_THROWS_WITH(j.at("a").asDouble(), doctest::Contains("expected number, found string"));
    CHECK_THROWS_WITH(j.at("missing"), doctest::Contains("'missing'"));
    CHECK_THROWS_AS(Json::parse("[1]").at(size_t(3)), std::out_of_range);
    CHECK_THROWS_AS(Json::parse("1.5").asInt(), std::runtime_error);
}

TEST_CASE("io: Json::parseFile names the file") {
    TempDir t("jsonfile");
    const std::string p = t / "summary.json";
    Json j = Json::object();
    j["x"] = 0.1;
    writeFileAtomic(p, j.dump() + "\n");
    CHECK(Json::parseFile(p) == j);
    writeFileAtomic(p, "{\"x\": }");
    CHECK_THROWS_WITH_AS(Json::parseFile(p), doctest::Contains(p.c_str()), JsonParseError);
    CHECK_THROWS_WITH_AS(Json::parseFile(t / "none.json"), doctest::Contains("none.json"), std::runtime_error);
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
