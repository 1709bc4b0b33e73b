#include "render/camera/camera_parse.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rasp {

namespace {

int hexDigit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/// [r, g, b] with components in [0, 1], or "#rrggbb".
Rgb8 parseColor(const YamlNode& n) {
    const char* expected = "a colour [r, g, b] with components in [0, 1], or \"#rrggbb\"";
    if (n.isSequence()) {
        if (n.size() != 3) n.failExpected(expected);
        const std::vector<YamlNode> c = n.items();
        auto byte = [](const YamlNode& x) {
            return static_cast<uint8_t>(std::lround(x.asDouble(Range::closed(0, 1)) * 255.0));
        };
        return {byte(c[0]), byte(c[1]), byte(c[2])};
    }
    if (!n.isScalar()) n.failExpected(expected);
    const std::string s = n.asString();
    if (s.size() != 7 || s[0] != '#') n.failExpected(expected);
    int v[6];
    for (int k = 0; k < 6; ++k)
        if ((v[k] = hexDigit(s[k + 1])) < 0) n.failExpected(expected);
    return {static_cast<uint8_t>(16 * v[0] + v[1]), static_cast<uint8_t>(16 * v[2] + v[3]),
            static_cast<uint8_t>(16 * v[4] + v[5])};
}

/// A sequence of exactly two items.
std::vector<YamlNode> pairOf(const YamlNode& n, const std::string& expected) {
    if (!n.isSequence() || n.size() != 2) n.failExpected(expected);
    return n.items();
}

}  // namespace

CameraDef parseCameraDef(const YamlNode& n) {
    n.expectMap({"name", "position", "look_at", "up", "vertical_fov_deg", "focal_length_mm", "sensor_height_mm",
                 "sensor_width_mm", "resolution", "fps", "exposure_s", "subframes", "color_by", "color",
                 "speed_range", "background", "colorbar", "timestamp", "playback_fps", "hide_tools"});
    CameraDef d;
    if (auto name = n.optionalString("name")) d.name = *name;
    d.position = n.requireVec3("position", "optical centre of the camera, world [m]");
    d.lookAt = n.requireVec3("look_at", "point the camera looks at, world [m]");
    if (auto up = n.optionalVec3("up")) d.up = *up;

    if (n.exactlyOneOf({"vertical_fov_deg", "focal_length_mm"},
                       "field of view [deg], or lens focal length [mm] with sensor_height_mm") == "vertical_fov_deg") {
        d.verticalFovDeg = n.requireDouble("vertical_fov_deg", "full vertical field of view [deg]", Range::open(0, 180));
    } else {
        d.focalLengthMm = n.requireDouble("focal_length_mm", "lens focal length [mm]", Range::positive());
        d.sensorHeightMm = n.requireDouble("sensor_height_mm", "height of the sensor area the image rows span [mm]",
                                           Range::positive());
    }
    // Only read with a focal length; findCameraProblem() below rejects them next to vertical_fov_deg.
    if (d.verticalFovDeg && n.has("sensor_height_mm"))
        d.sensorHeightMm = n.at("sensor_height_mm", "").asDouble(Range::positive());
    d.sensorWidthMm = n.optionalDouble("sensor_width_mm", Range::positive());

    const std::vector<YamlNode> res = pairOf(n.at("resolution", "[width, height] of the image [px]"),
                                             "[width, height] in pixels, e.g. [1280, 800]");
    d.width = res[0].asInt(Range::atLeast(1));
    d.height = res[1].asInt(Range::atLeast(1));

    d.fps = n.requireDouble("fps", "frame rate [1/s]", Range::positive());
    d.exposureS = n.optionalDouble("exposure_s", Range::nonNegative()).value_or(d.exposureS);
    d.subframes = n.optionalInt("subframes", Range::atLeast(1)).value_or(d.subframes);

    if (auto mode = n.optionalEnum("color_by", {"speed", "id", "fixed"}))
        d.coloring.mode = *mode == "speed" ? ColorBy::Speed : *mode == "id" ? ColorBy::Id : ColorBy::Fixed;
    if (auto c = n.find("color")) d.coloring.fixed = parseColor(*c);
    if (auto r = n.find("speed_range")) {
        const std::vector<YamlNode> mm = pairOf(*r, "a speed range [min, max] in m/s");
        d.coloring.speedMin = mm[0].asDouble(Range::nonNegative());
        d.coloring.speedMax = mm[1].asDouble(Range::nonNegative());
    }
    if (auto b = n.find("background")) d.background = parseColor(*b);
    d.showColorBar = n.optionalBool("colorbar").value_or(d.showColorBar);
    d.showTime = n.optionalBool("timestamp").value_or(d.showTime);
    d.playbackFps = n.optionalDouble("playback_fps", Range::positive()).value_or(d.playbackFps);
    if (auto h = n.find("hide_tools")) {
        h->expectSequence();
        for (const YamlNode& t : h->items()) d.hideTools.push_back(t.asString());  // names checked by the scene
    }

    if (const auto p = findCameraProblem(d)) {
        // Locate the problem at its key; "resolution" problems and the like sit on keys that exist, the
        // few that may not (an "up" left at its default) fall back to the block itself.
        if (const auto key = n.find(p->key)) key->fail(p->message);
        n.fail(p->message);
    }
    return d;
}

std::vector<CameraDef> parseCameraList(const YamlNode& n, double dt, const std::vector<std::string>& toolNames) {
    n.expectSequence();
    std::vector<CameraDef> out;
    std::vector<YamlNode> names;
    for (const YamlNode& c : n.items()) {
        CameraDef def = parseCameraDef(c);
        for (const YamlNode& prev : names)
            if (prev.asString() == def.name)
                c.at("name", "").fail("duplicate camera name '" + def.name + "' (also used at " + prev.where() + ")");
        if (c.has("name")) names.push_back(c.at("name", ""));
        // A frame interval shorter than a step cannot be honoured: frames would repeat states.
        if (def.fps * dt > 1.0 + 1e-9)
            c.at("fps", "").fail("expected a frame rate of at most 1/time.dt = " + std::to_string(1.0 / dt) +
                                 " frames/s (one frame per step), found " + c.at("fps", "").describe());
        for (const std::string& t : def.hideTools)
            if (std::find(toolNames.begin(), toolNames.end(), t) == toolNames.end())
                c.at("hide_tools", "").fail("expected names of tools " + quotedList(toolNames) + ", found '" + t + "'");
        out.push_back(std::move(def));
    }
    return out;
}

namespace {
/// Shortest text that reads back as exactly `v` (YAML and strtod agree on it).
std::string exactNumber(double v) {
    char b[40];
    for (int digits = 15; digits <= 17; ++digits) {
        std::snprintf(b, sizeof b, "%.*g", digits, v);
        if (std::strtod(b, nullptr) == v) break;
    }
    std::string s = b;
    // "1e-05" is a YAML 1.2 float only with a dot or digits around the e in some readers: keep yaml-cpp
    // and humans happy by always writing a mantissa with a dot when there is an exponent.
    const size_t e = s.find('e');
    if (e != std::string::npos && s.find('.') == std::string::npos) s.insert(e, ".0");
    return s;
}
std::string vec3Text(const Vec3& v) {
    return "[" + exactNumber(v.x()) + ", " + exactNumber(v.y()) + ", " + exactNumber(v.z()) + "]";
}
std::string colorText(Rgb8 c) {
    char b[16];
    std::snprintf(b, sizeof b, "\"#%02x%02x%02x\"", c.r, c.g, c.b);
    return b;
}
}  // namespace

std::string cameraListYaml(const std::vector<CameraDef>& cameras) {
    std::string y = "cameras:\n";
    for (const CameraDef& d : cameras) {
        y += "  - name: " + d.name + "\n";
        y += "    position: " + vec3Text(d.position) + "\n";
        y += "    look_at: " + vec3Text(d.lookAt) + "\n";
        y += "    up: " + vec3Text(d.up) + "\n";
        if (d.verticalFovDeg) y += "    vertical_fov_deg: " + exactNumber(*d.verticalFovDeg) + "\n";
        if (d.focalLengthMm) y += "    focal_length_mm: " + exactNumber(*d.focalLengthMm) + "\n";
        if (d.sensorHeightMm) y += "    sensor_height_mm: " + exactNumber(*d.sensorHeightMm) + "\n";
        if (d.sensorWidthMm) y += "    sensor_width_mm: " + exactNumber(*d.sensorWidthMm) + "\n";
        y += "    resolution: [" + std::to_string(d.width) + ", " + std::to_string(d.height) + "]\n";
        y += "    fps: " + exactNumber(d.fps) + "\n";
        y += "    exposure_s: " + exactNumber(d.exposureS) + "\n";
        y += "    subframes: " + std::to_string(d.subframes) + "\n";
        const ParticleColoring& c = d.coloring;
        y += std::string("    color_by: ") +
             (c.mode == ColorBy::Speed ? "speed" : c.mode == ColorBy::Id ? "id" : "fixed") + "\n";
        y += "    color: " + colorText(c.fixed) + "\n";
        y += "    speed_range: [" + exactNumber(c.speedMin) + ", " + exactNumber(c.speedMax) + "]\n";
        y += "    background: " + colorText(d.background) + "\n";
        y += std::string("    colorbar: ") + (d.showColorBar ? "true" : "false") + "\n";
        y += std::string("    timestamp: ") + (d.showTime ? "true" : "false") + "\n";
        y += "    playback_fps: " + exactNumber(d.playbackFps) + "\n";
        y += "    hide_tools: [";
        for (size_t k = 0; k < d.hideTools.size(); ++k) y += (k ? ", " : "") + d.hideTools[k];
        y += "]\n";
    }
    return y;
}

}  // namespace rasp
