#pragma once
// ParaView-readable output: VTK XML PolyData (.vtp) for particles and tool meshes, and the .pvd
// collection that strings them into a time series.
//
// Arrays are written inline as format="binary": base64 of a UInt64 byte count followed by the raw
// host-order values (one base64 stream, as vtkXMLWriter writes it without a compressor). That is about
// a third of the size of %.17g ASCII, much faster, and bit-exact. Every file goes through
// writeFileAtomic, so an interrupted run never leaves a truncated .vtp or .pvd behind.
#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/core/types.h"

namespace rasp {

/// A named per-point (or per-cell) scalar array.
using NamedScalars = std::vector<std::pair<std::string, std::vector<double>>>;

/// One particle snapshot. `position` is required; every other array is either empty (not written) or
/// has one entry per particle (else std::invalid_argument).
struct ParticleSnapshot {
    std::vector<Vec3> position;         ///< [m]
    std::vector<Vec3> velocity;         ///< [m/s]; also gives the "speed" array
    std::vector<Vec3> angularVelocity;  ///< [rad/s], written as "angular_velocity"
    std::vector<double> radius;         ///< [m]
    std::vector<int64_t> id;
    NamedScalars extraScalars;          ///< e.g. {"coordination", ...}
    double time = std::numeric_limits<double>::quiet_NaN();  ///< [s]; finite → FieldData "TimeValue"
};

/// Writes a PolyData with one vertex cell per particle (so ParaView draws the points and the Glyph
/// filter works directly) and PointData "velocity", "angular_velocity", "radius", "id", "speed" and the
/// extra scalars. Throws std::runtime_error if the file cannot be written.
void writeParticlesVtp(const std::string& path, const ParticleSnapshot& p);

/// One triangle mesh snapshot in world coordinates. Optional arrays as in ParticleSnapshot.
struct MeshSnapshot {
    std::vector<Vec3> vertices;                 ///< [m], world frame
    std::vector<std::array<int, 3>> triangles;  ///< vertex indices (checked)
    std::vector<Vec3> velocity;                 ///< per vertex [m/s] (surface velocity)
    NamedScalars pointScalars;                  ///< per vertex
    NamedScalars cellScalars;                   ///< per triangle (e.g. wear, pressure)
    double time = std::numeric_limits<double>::quiet_NaN();  ///< [s]; finite → FieldData "TimeValue"
};

/// Writes a PolyData with Polys. Throws std::invalid_argument for sizes or indices that do not match.
void writeMeshVtp(const std::string& path, const MeshSnapshot& m);

/// Surface velocity of rigidly moving vertices: v + ω × (x − c).
std::vector<Vec3> rigidSurfaceVelocity(const std::vector<Vec3>& worldVertices, const Vec3& linearVelocity,
                                       const Vec3& angularVelocity, const Vec3& center);

/// The .pvd time series. `file` entries are relative to the .pvd's directory.
class PvdCollection {
public:
    struct Entry {
        double time;
        std::string file;
        int part;
    };

    explicit PvdCollection(std::string path) : path_(std::move(path)) {}

    /// Reads an existing .pvd (as written by write(); any VTK Collection file with DataSet timestep/
    /// file[/part] attributes). A missing file gives an empty collection, so a resumed run that had
    /// not written any output yet starts a new series; a malformed one throws std::runtime_error.
    static PvdCollection load(const std::string& path);

    /// Adds a dataset; one with the same time and part replaces the earlier entry (a resumed run
    /// rewriting the output at its restart time).
    void add(double time, const std::string& relativeFile, int part = 0);
    /// Drops entries with time > t (on --resume from a checkpoint at t).
    void dropAfter(double t);
    /// Writes the .pvd atomically. Times are written in shortest round-trip form, so load() gives
    /// back exactly the doubles that were added.
    void write() const;

    const std::vector<Entry>& entries() const { return entries_; }
    const std::string& path() const { return path_; }

private:
    std::string path_;
    std::vector<Entry> entries_;
};

}  // namespace rasp
