#pragma once
// From image tracks to the world and to the study's flow metrics: tracks.csv (the `flow_tracks` format
// that `sandbox diagnose` reads) and metrics.json / metrics.csv in the schema of a simulation run
// (sandbox/output/flow_metrics.h), so footage and simulation are measured by the same numbers.
//
// Velocity of a track: the least-squares straight line through its first `fitFrames` world points,
// position against time, evaluated at the mean time of those points. For a ballistic path (constant
// acceleration) and equally spaced frames the slope of that line equals the exact velocity at the mean
// time (the quadratic term is symmetric about the mean and drops out of the slope), so gravity causes
// no bias; noise of σ per point gives σ_v = σ / sqrt(Σ (t_k − t̄)²). The metrics then use the same
// conventions as a run (sandbox/output/flow_angles.h): speed |v|, elevation and azimuth in the flow frame.
//
// Observability with one camera: the points lie on the chosen plane, so only the velocity's in-plane
// part is measured. Elevation is observable if the plane contains `up` (a side view: its normal is
// horizontal); azimuth if the plane is horizontal (a top view). An unobservable angle is written as
// "observable": false with no statistics in metrics.json and as nan in metrics.csv; the speed is always
// the in-plane speed.
#include <string>
#include <vector>

#include "sandbox/output/flow_angles.h"
#include "sandbox/core/json_fwd.h"
#include "sandbox/track/track_camera.h"
#include "sandbox/track/track_link.h"

namespace rasp {

struct WorldTrackPoint {
    double t = 0;             ///< [s]
    Vec3 x = Vec3::Zero();    ///< on the plane [m]
    double u = 0, v = 0;      ///< image position [px]
};

struct WorldTrack {
    int id = 0;
    std::vector<WorldTrackPoint> points;
    double fitTime = 0;       ///< time at which `velocity` applies, the mean time of the fit [s]
    Vec3 fitPosition = Vec3::Zero();  ///< position of the fitted line at fitTime [m]
    Vec3 velocity = Vec3::Zero();     ///< [m/s]
};

/// Frame timing: frame k is taken at t = k / fps + timeOffset (timeOffset = half the exposure puts the
/// time at the middle of a motion-blurred exposure, where the blurred centroid is).
struct FrameTiming {
    double fps = 0;          ///< [1/s]
    double timeOffset = 0;   ///< [s]
};

/// Maps image tracks onto the plane and fits their velocities over the first fitFrames (≥ 2) points.
/// Points whose ray misses the plane are dropped; a track left with < 2 points is dropped.
std::vector<WorldTrack> toWorld(const std::vector<ImageTrack>& tracks, const CalibratedCamera& cam,
                                const WorldPlane& plane, const FrameTiming& timing, int fitFrames);

/// The simulation's rule (sandbox/output/flow_metrics.h) applied to tracks: a track counts once, where it first
/// crosses `surface` in the direction of its normal (consecutive points with signed distance ≤ 0, then
/// > 0) at a crossing point inside `bounds` (if given; the point linearly interpolated between the two
/// points). Its velocity is refitted over the fitFrames points centred on the crossing (shifted to stay
/// inside the track), and fitPosition becomes the crossing point. Tracks that never cross are dropped.
struct Box3 {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  ///< [m]
};
std::vector<WorldTrack> atSurfaceCrossing(const std::vector<WorldTrack>& tracks, const WorldPlane& surface,
                                          const Box3* bounds, int fitFrames);

/// Which flow angles a single camera on `plane` observes (see the top of this file).
struct Observability {
    bool elevation = false;
    bool azimuth = false;
};
Observability observability(const WorldPlane& plane, const FlowFrame& frame);

/// tracks.csv text: header "track,t,x,y,z", one row per point, %.9g, SI units.
std::string tracksCsv(const std::vector<WorldTrack>& tracks);

/// metrics.json content in the schema of a run's (flow_metrics.cpp report): scene, time, window, frame,
/// cuttings {count, mass: null}, metrics {speed, elevation, azimuth}, plus "source": "tracker" and a
/// "tracking" block (plane, observability, fit frames, and `extra` merged in).
Json trackMetricsJson(const std::vector<WorldTrack>& tracks, const FlowFrame& frame, const WorldPlane& plane,
                      const std::string& sourceName, int fitFrames, int bins, const Json& extra);

/// metrics.csv text in a run's columns (id,time,x,y,z,vx,vy,vz,speed,elevation_deg,azimuth_deg,mass,
/// detected_by,fate); mass nan (not measured), detected_by "track", fate "unknown".
std::string trackMetricsCsv(const std::vector<WorldTrack>& tracks, const FlowFrame& frame, const WorldPlane& plane);

}  // namespace rasp
