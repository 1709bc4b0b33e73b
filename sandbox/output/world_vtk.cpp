#include "sandbox/output/world_vtk.h"

#include <algorithm>
#include <cstdio>

#include "sandbox/geometry/mesh_collider.h"

namespace rasp {

std::string stepName(long long step) {
    char b[32];
    std::snprintf(b, sizeof b, "%09lld", step);
    return b;
}

ParticleSnapshot particleSnapshot(const World& w) {
    ParticleSnapshot p;
    p.position = w.x;
    p.velocity = w.v;
    p.angularVelocity = w.omega;
    p.radius = w.radius;
    p.id.resize(w.size());
    for (size_t i = 0; i < w.size(); ++i) p.id[i] = int64_t(i);
    std::vector<double> mat(w.material.begin(), w.material.end()), clump(w.clump.begin(), w.clump.end());
    p.extraScalars = {{"material", mat}, {"clump", clump}};
    p.time = w.time;
    return p;
}

double planePatchHalfSize(const World& w) {
    Aabb b;
    for (const Vec3& x : w.x) b.extend(x);
    return b.valid() ? std::max(0.6 * (b.hi - b.lo).maxCoeff(), 10 * w.maxRadius()) : 0.05;
}

MeshSnapshot toolSnapshot(const World& w, const Tool& tool, double planeHalf) {
    MeshSnapshot m;
    if (tool.collider) {
        for (const Vec3& v : tool.collider->mesh().vertices) m.vertices.push_back(tool.pose.rotation * v + tool.pose.origin);
        m.triangles = tool.collider->mesh().triangles;
    } else {
        // An infinite plane is drawn as a square patch around the particles.
        const Vec3 a = tool.pose.rotation * (tool.planeNormalLocal.unitOrthogonal());
        const Vec3 n = tool.pose.rotation * tool.planeNormalLocal;
        const Vec3 b = n.cross(a);
        for (int c = 0; c < 4; ++c)
            m.vertices.push_back(tool.pose.origin + planeHalf * (((c & 1) ? 1.0 : -1.0) * a + ((c & 2) ? 1.0 : -1.0) * b));
        m.triangles = {{0, 1, 3}, {0, 3, 2}};
    }
    m.velocity = rigidSurfaceVelocity(m.vertices, tool.pose.velocity, tool.pose.omega, tool.pose.axisPoint);
    m.time = w.time;
    return m;
}

}  // namespace rasp
