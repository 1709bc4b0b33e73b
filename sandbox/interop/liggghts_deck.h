#pragma once
// A LIGGGHTS 3.8 input deck for a built world: the deck text, its data file, the tool meshes (ASCII STL
// in metres, placed at t = 0), the motion schedule and the manifest `sandbox import liggghts` reads.
// What maps onto what, and why, is in docs/scale-out.md.
#include <string>
#include <vector>

#include "sandbox/engine/world.h"
#include "sandbox/scene/scene.h"

namespace rasp {

/// File names inside an export folder, shared by the export and the import.
namespace liggghts_files {
inline const char* const kDeck = "in.liggghts";
inline const char* const kData = "particles.data";
inline const char* const kManifest = "rasp_export.json";
inline const char* const kLog = "log.liggghts";
inline const char* const kDumpDir = "dump";
inline const char* const kFinalDump = "dump/final.dump";
inline const char* const kLoadDir = "loads";
inline const char* const kMeshDir = "meshes";
inline const char* const kDropFile = "experiment/drop_particle.txt";
}  // namespace liggghts_files

/// One run segment of the deck: steps [firstStep, lastStep) with the motions active in them.
struct MotionSegment {
    long long firstStep = 0, lastStep = 0;
    struct Move {
        int tool = 0;
        bool rotation = false;  ///< else translation
    };
    std::vector<Move> moves;
};

/// The segments of [0, steps): a new one wherever a tool motion starts or stops (its start, stop, or
/// the step it reaches max_angle_deg / max_travel), since a LIGGGHTS move/mesh fix moves for as long as
/// it exists.
std::vector<MotionSegment> motionSegments(const World& w, long long steps);

/// Writes the deck, data file, meshes, README and manifest into `dir` (created). `scenePath` and
/// `overrides` are recorded in the manifest so that the import rebuilds the same scene.
void writeLiggghtsDeck(const Scene& scene, const World& w, const std::string& scenePath,
                       const std::vector<std::string>& overrides, const std::string& dir);

}  // namespace rasp
