#pragma once
// Which particles can touch a tool before the neighbour list is next rebuilt: the tool loop visits only
// these, instead of testing every particle against every tool in every step.
//
// Why: on a settled bed in its five-plane tray most of the tool loop's instructions were spent
// rejecting the many particles that touch no tool (callgrind; docs/performance.md, "Design decisions").
//
// Why it is exact (the same contacts, the same bits as testing every particle): let the list be made
// from the positions x_c of one step. Until the neighbour list is next rebuilt, every particle stays
// within skin/2 of its position at that build (sandbox/engine/neighbor_list.h: a particle moving farther
// triggers the rebuild), and so did x_c: it moves at most one skin from x_c. A tool is "covered" while it
// moved at most skin/2 since the list was made (a rotating mesh: its swept envelope, which does not
// turn; anything else: the same rotation bit for bit). A particle whose sphere, grown by 1.5 skin,
// missed every tool region at x_c therefore cannot touch any covered tool until the list is remade.
// Particles that held tool contacts when the list was made are listed too, so every particle with a
// contact is visited and its contact list is kept or cleared as before. The list is remade when the
// neighbour list was rebuilt, or when a tool is no longer covered (a rotating mesh without an envelope:
// every step, as costly as testing everything, which is what it replaces).
#include <vector>

#include "sandbox/core/types.h"
#include "sandbox/engine/world.h"

namespace rasp {

class ToolCandidates {
public:
    /// True if the list is valid for this step: made after neighbour-list build `listBuild`, and every
    /// tool still covered.
    bool valid(const World& w, long long listBuild, double skin) const;

    /// Remakes the list from the current positions and tool poses. toolBoxes: each mesh tool's world
    /// AABB this step (unused for planes); planeNormals: each plane's world normal this step.
    void make(const World& w, const std::vector<Aabb>& toolBoxes, const std::vector<Vec3>& planeNormals,
              long long listBuild, double skin);

    /// The listed particles, ascending.
    const std::vector<int>& particles() const { return index_; }

private:
    struct ToolAtMake {
        Mat3 rotation;
        Vec3 origin;
        Vec3 axisPoint;
    };
    std::vector<int> index_;
    std::vector<char> flag_;
    std::vector<ToolAtMake> tools_;
    long long listBuild_ = -1;
    double skin_ = -1;
};

}  // namespace rasp
