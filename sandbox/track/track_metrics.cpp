#include "sandbox/track/track_metrics.h"
#include "sandbox/core/json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sandbox/output/flow_metrics.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {

/// Least-squares line through points [first, first + m): slope (velocity), mean time and mean position.
void fitLine(WorldTrack& wt, size_t first, size_t m) {
    double tm = 0;
    Vec3 xm = Vec3::Zero();
    for (size_t k = first; k < first + m; ++k) {
        tm += wt.points[k].t;
        xm += wt.points[k].x;
    }
    tm /= double(m);
    xm /= double(m);
    double stt = 0;
    Vec3 stx = Vec3::Zero();
    for (size_t k = first; k < first + m; ++k) {
        const double dt = wt.points[k].t - tm;
        stt += dt * dt;
        stx += dt * (wt.points[k].x - xm);
    }
    wt.fitTime = tm;
    wt.fitPosition = xm;
    wt.velocity = stx / stt;
}

}  // namespace

std::vector<WorldTrack> atSurfaceCrossing(const std::vector<WorldTrack>& tracks, const WorldPlane& surface,
                                          const Box3* bounds, int fitFrames) {
    std::vector<WorldTrack> out;
    const Vec3 n = surface.normal.normalized();
    for (const WorldTrack& t : tracks) {
        for (size_t k = 1; k < t.points.size(); ++k) {
            const double d0 = (t.points[k - 1].x - surface.point).dot(n);
            const double d1 = (t.points[k].x - surface.point).dot(n);
            if (!(d0 <= 0 && d1 > 0)) continue;
            const double f = d1 / (d1 - d0);
            const Vec3 x = t.points[k].x - f * (t.points[k].x - t.points[k - 1].x);
            if (bounds && !((x.array() >= bounds->lo.array()).all() && (x.array() <= bounds->hi.array()).all())) continue;
            WorldTrack c = t;
            const size_t m = std::min<size_t>(std::max(2, fitFrames), t.points.size());
            // Window of m points centred on the crossing (between k − 1 and k), kept inside the track.
            const long first = std::clamp(long(k) - long(m / 2), 0L, long(t.points.size() - m));
            fitLine(c, size_t(first), m);
            // fitTime stays the window's mean time, where the fitted velocity is exact (the crossing is
            // within half a window of it; gravity changes v by ≤ g·m/(2 fps) there, 0.012 m/s for 5
            // frames at 2000 frames/s).
            c.fitPosition = x;
            out.push_back(std::move(c));
            break;
        }
    }
    return out;
}

std::vector<WorldTrack> toWorld(const std::vector<ImageTrack>& tracks, const CalibratedCamera& cam,
                                const WorldPlane& plane, const FrameTiming& timing, int fitFrames) {
    std::vector<WorldTrack> out;
    for (const ImageTrack& it : tracks) {
        WorldTrack wt;
        wt.id = it.id;
        for (const TrackPoint& p : it.points) {
            const PlanePoint q = pixelToPlane(cam, plane, p.u, p.v);
            if (!q.ok) continue;
            wt.points.push_back({p.frame / timing.fps + timing.timeOffset, q.x, p.u, p.v});
        }
        if (wt.points.size() < 2) continue;
        fitLine(wt, 0, std::min<size_t>(std::max(2, fitFrames), wt.points.size()));
        out.push_back(std::move(wt));
    }
    return out;
}

Observability observability(const WorldPlane& plane, const FlowFrame& frame) {
    const double c = std::abs(plane.normal.normalized().dot(frame.up));
    return {c < 1e-6, c > 1.0 - 1e-12};
}

std::string tracksCsv(const std::vector<WorldTrack>& tracks) {
    std::string s = "track,t,x,y,z\n";
    char line[160];
    for (const WorldTrack& t : tracks)
        for (const WorldTrackPoint& p : t.points) {
            std::snprintf(line, sizeof line, "%d,%.9g,%.9g,%.9g,%.9g\n", t.id, p.t, p.x.x(), p.x.y(), p.x.z());
            s += line;
        }
    return s;
}

namespace {
Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
}  // namespace

Json trackMetricsJson(const std::vector<WorldTrack>& tracks, const FlowFrame& frame, const WorldPlane& plane,
                      const std::string& sourceName, int fitFrames, int bins, const Json& extra) {
    const Observability obs = observability(plane, frame);
    std::vector<double> speed, elevation, azimuth;
    double t0 = INFINITY, t1 = -INFINITY;
    for (const WorldTrack& t : tracks) {
        speed.push_back(t.velocity.norm());
        elevation.push_back(elevationDeg(t.velocity, frame));
        azimuth.push_back(azimuthDeg(t.velocity, frame));
        t0 = std::min(t0, t.points.front().t);
        t1 = std::max(t1, t.points.back().t);
    }
    Json j = Json::object();
    j["scene"] = sourceName;
    j["source"] = "tracker";
    j["time"] = tracks.empty() ? Json(nullptr) : Json(t1);
    j["window"]["start"] = tracks.empty() ? Json(nullptr) : Json(t0);
    j["window"]["stop"] = tracks.empty() ? Json(nullptr) : Json(t1);
    j["frame"]["forward"] = vec(frame.forward);
    j["frame"]["up"] = vec(frame.up);
    j["frame"]["left"] = vec(frame.left());
    j["cuttings"]["count"] = int64_t(tracks.size());
    j["cuttings"]["mass"] = nullptr;  // footage does not weigh the cuttings
    j["cuttings"]["detected_by_speed"] = int64_t(0);
    j["metrics"]["speed"] = metricJson(speed, summarize(speed), histogramAuto(speed, bins), {}, "m/s");
    j["metrics"]["speed"]["observable"] = true;
    j["metrics"]["speed"]["in_plane"] = true;
    if (obs.elevation) {
        j["metrics"]["elevation"] =
            metricJson(elevation, summarize(elevation), histogram(elevation, -90.0, 90.0, bins), {}, "deg");
        j["metrics"]["elevation"]["observable"] = true;
    } else {
        j["metrics"]["elevation"]["unit"] = "deg";
        j["metrics"]["elevation"]["observable"] = false;
    }
    if (obs.azimuth && !azimuth.empty()) {
        const AzimuthSummary az = summarizeAzimuth(azimuth);
        const std::vector<double> un = unwrapAboutDeg(azimuth, az.unwrapCentre);
        Json azj = metricJson(un, az.linear, histogram(un, az.unwrapCentre - 180.0, az.unwrapCentre + 180.0, bins),
                              {}, "deg");
        azj["circular_mean"] = az.circularMean;
        azj["resultant_length"] = az.resultantLength;
        azj["unwrap_centre"] = az.unwrapCentre;
        azj["observable"] = true;
        j["metrics"]["azimuth"] = azj;
    } else {
        j["metrics"]["azimuth"]["unit"] = "deg";
        j["metrics"]["azimuth"]["observable"] = obs.azimuth;
        j["metrics"]["azimuth"]["n"] = int64_t(0);
    }
    Json tr = Json::object();
    tr["plane"]["point"] = vec(plane.point);
    tr["plane"]["normal"] = vec(plane.normal);
    tr["velocity_fit_frames"] = int64_t(fitFrames);
    for (const auto& [k, v] : extra.items()) tr[k] = v;
    j["tracking"] = tr;
    return j;
}

std::string trackMetricsCsv(const std::vector<WorldTrack>& tracks, const FlowFrame& frame, const WorldPlane& plane) {
    const Observability obs = observability(plane, frame);
    std::string csv = "id,time,x,y,z,vx,vy,vz,speed,elevation_deg,azimuth_deg,mass,detected_by,fate\n";
    char line[640];
    for (const WorldTrack& t : tracks) {
        const Vec3& x = t.fitPosition;
        const Vec3& v = t.velocity;
        const double e = obs.elevation ? elevationDeg(v, frame) : NAN;
        const double a = obs.azimuth ? azimuthDeg(v, frame) : NAN;
        std::snprintf(line, sizeof line, "%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,nan,track,unknown\n",
                      t.id, t.fitTime, x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), v.norm(), e, a);
        csv += line;
    }
    return csv;
}

}  // namespace rasp
