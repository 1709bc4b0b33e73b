#include "render/frames/frame_state.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "render/image/color_map.h"
#include "render/image/overlay.h"
#include "sandbox/core/binary_blob.h"
#include "sandbox/geometry/mesh_collider.h"

namespace rasp {

namespace {
constexpr char kSceneMagic[8] = {'R', 'A', 'S', 'P', 'F', 'S', 'C', '1'};
constexpr char kStateMagic[8] = {'R', 'A', 'S', 'P', 'F', 'S', 'T', '1'};

void checkMagic(const std::string& bytes, const char (&magic)[8], const std::string& file, const char* what) {
    if (bytes.size() < 8 || std::memcmp(bytes.data(), magic, 8) != 0)
        throw InputError("'" + file + "' is not a rasp-dem " + what + " file (wrong or missing header)");
}
}  // namespace

FrameScene captureFrameScene(const World& w, double planeHalfSize) {
    FrameScene s;
    s.dt = w.dt;
    for (const Tool& t : w.tools) {
        FrameScene::ToolShape shape;
        shape.name = t.def.name;
        if (t.collider) {
            shape.mesh = t.collider->mesh();
        } else {
            // An analytic plane is infinite: a square patch about the tool origin, as the VTK output draws it.
            shape.isPlane = true;
            const Vec3 n = t.planeNormalLocal.normalized();
            const Vec3 a = n.unitOrthogonal(), c = n.cross(a);
            for (int k = 0; k < 4; ++k)
                shape.mesh.vertices.push_back(planeHalfSize *
                                              (((k & 1) ? 1.0 : -1.0) * a + ((k & 2) ? 1.0 : -1.0) * c));
            shape.mesh.triangles = {{0, 1, 3}, {0, 3, 2}};
        }
        s.tools.push_back(std::move(shape));
    }
    return s;
}

FrameState captureFrameState(const World& w) {
    FrameState s;
    s.time = w.time;
    s.step = w.step;
    const size_t n = w.size();
    s.x.resize(3 * n);
    s.radius.resize(n);
    s.speed.resize(n);
    for (size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) s.x[3 * i + size_t(k)] = float(w.x[i][k]);
        s.radius[i] = float(w.radius[i]);
        s.speed[i] = float(w.v[i].norm());
    }
    for (const Tool& t : w.tools) s.tools.push_back({t.pose.rotation, t.pose.origin});
    return s;
}

std::string encodeFrameScene(const FrameScene& s) {
    BlobWriter b;
    b.buf.append(kSceneMagic, 8);
    b.pod(s.dt);
    b.pod(uint64_t(s.tools.size()));
    for (const FrameScene::ToolShape& t : s.tools) {
        b.str(t.name);
        b.pod(uint8_t(t.isPlane));
        b.vec(t.mesh.vertices);
        b.vec(t.mesh.triangles);
    }
    return b.buf;
}

FrameScene decodeFrameScene(const std::string& bytes, const std::string& file) {
    checkMagic(bytes, kSceneMagic, file, "frame-scene");
    BlobReader r(bytes, "frame-scene file '" + file + "'", 8);
    FrameScene s;
    r.pod(s.dt);
    const uint64_t n = r.pod<uint64_t>();
    if (!(s.dt > 0) || n > 100000) r.fail();
    for (uint64_t k = 0; k < n; ++k) {
        FrameScene::ToolShape t;
        r.str(t.name);
        t.isPlane = r.pod<uint8_t>() != 0;
        r.vec(t.mesh.vertices);
        r.vec(t.mesh.triangles);
        if (!t.mesh.isValid()) r.fail();
        s.tools.push_back(std::move(t));
    }
    if (!r.atEnd()) r.fail();
    return s;
}

std::string encodeFrameState(const FrameState& s) {
    BlobWriter b;
    b.buf.append(kStateMagic, 8);
    b.pod(s.time);
    b.pod(int64_t(s.step));
    b.vec(s.x);
    b.vec(s.radius);
    b.vec(s.speed);
    b.vec(s.tools);
    return b.buf;
}

FrameState decodeFrameState(const std::string& bytes, const std::string& file) {
    checkMagic(bytes, kStateMagic, file, "frame-state");
    BlobReader r(bytes, "frame-state file '" + file + "'", 8);
    FrameState s;
    r.pod(s.time);
    s.step = r.pod<int64_t>();
    r.vec(s.x);
    r.vec(s.radius);
    r.vec(s.speed);
    r.vec(s.tools);
    if (!r.atEnd() || s.x.size() != 3 * s.radius.size() || s.speed.size() != s.radius.size()) r.fail();
    return s;
}

std::string frameStateFileName(long long step) {
    char b[40];
    std::snprintf(b, sizeof b, "state_%09lld.bin", step);
    return b;
}

FrameContent frameContent(const CameraDef& def, const FrameScene& scene, const FrameState& state) {
    if (state.tools.size() != scene.tools.size())
        throw InputError("frame state at t = " + std::to_string(state.time) + " s has " +
                         std::to_string(state.tools.size()) + " tool poses, the scene " +
                         std::to_string(scene.tools.size()) + " tools");
    FrameContent f;
    const size_t n = state.particles();
    f.sphereCenters.resize(n);
    f.sphereRadii.resize(n);
    f.sphereColors.resize(n);
    for (size_t i = 0; i < n; ++i) {
        f.sphereCenters[i] = Vec3(state.x[3 * i], state.x[3 * i + 1], state.x[3 * i + 2]);
        f.sphereRadii[i] = state.radius[i];
        f.sphereColors[i] = particleColor(def.coloring, i, state.speed[i]);
    }
    for (size_t t = 0; t < scene.tools.size(); ++t) {
        const FrameScene::ToolShape& tool = scene.tools[t];
        if (std::find(def.hideTools.begin(), def.hideTools.end(), tool.name) != def.hideTools.end()) continue;
        MeshDraw m;
        m.mesh = &tool.mesh;
        m.rotation = state.tools[t].rotation;
        m.origin = state.tools[t].origin;
        if (tool.isPlane) m.color = Rgb8{90, 90, 95};
        f.meshes.push_back(m);
    }
    f.background = def.background;
    if (def.showTime) f.overlayLines.push_back(formatTimeStamp(state.time));
    if (def.showColorBar && def.coloring.mode == ColorBy::Speed)
        f.colorBar = ColorBarSpec{def.coloring.speedMin, def.coloring.speedMax, "speed [m/s]"};
    return f;
}

}  // namespace rasp
