#include "sandbox/engine/tool_candidates.h"

#include "sandbox/core/parallel_loop.h"

namespace rasp {

bool ToolCandidates::valid(const World& w, long long listBuild, double skin) const {
    if (listBuild != listBuild_ || skin != skin_ || tools_.size() != w.tools.size()) return false;
    const double lim2 = 0.25 * skin * skin;
    for (size_t t = 0; t < w.tools.size(); ++t) {
        const Tool& tool = w.tools[t];
        const ToolAtMake& m = tools_[t];
        if (tool.hasEnvelope) {
            // The envelope is a cylinder about a fixed world axis through pose.axisPoint: only that
            // point's travel moves it.
            if ((tool.pose.axisPoint - m.axisPoint).squaredNorm() > lim2) return false;
        } else if (tool.pose.rotation != m.rotation || (tool.pose.origin - m.origin).squaredNorm() > lim2) {
            return false;
        }
    }
    return true;
}

void ToolCandidates::make(const World& w, const std::vector<Aabb>& toolBoxes, const std::vector<Vec3>& planeNormals,
                          long long listBuild, double skin) {
    const int n = int(w.size());
    const int nt = int(w.tools.size());
    // 1.5 skin: one skin for the particle's own travel until the next neighbour-list build, half a skin
    // for the tool's (header).
    const double margin = 1.5 * skin;
    flag_.resize(size_t(n));
    char* flag = flag_.data();
    particleLoop(n, [&](int i) {
        char near = w.toolContacts[size_t(i)].empty() ? 0 : 1;
        const Vec3 xi = w.x[size_t(i)];
        const double reach = w.radius[size_t(i)] + margin;
        for (int t = 0; t < nt && !near; ++t) {
            const Tool& tool = w.tools[size_t(t)];
            if (tool.hasEnvelope) {
                near = tool.nearEnvelope(xi, reach) ? 1 : 0;
            } else if (tool.collider) {
                const Aabb& b = toolBoxes[size_t(t)];
                const Vec3 r = Vec3::Constant(reach);
                near = (((xi - r).array() <= b.hi.array()).all() && ((xi + r).array() >= b.lo.array()).all()) ? 1 : 0;
            } else {
                const double dist = (xi - tool.pose.origin).dot(planeNormals[size_t(t)]);
                near = (dist < reach && dist > -reach) ? 1 : 0;
            }
        }
        flag[i] = near;
    });
    index_.clear();
    for (int i = 0; i < n; ++i)
        if (flag[i]) index_.push_back(i);
    tools_.resize(size_t(nt));
    for (int t = 0; t < nt; ++t)
        tools_[size_t(t)] = {w.tools[size_t(t)].pose.rotation, w.tools[size_t(t)].pose.origin,
                             w.tools[size_t(t)].pose.axisPoint};
    listBuild_ = listBuild;
    skin_ = skin;
}

}  // namespace rasp
