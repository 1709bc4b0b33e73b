#include "sandbox/track/track_link.h"

#include <algorithm>
#include <tuple>

namespace rasp {

namespace {

/// Least-squares slope [px/frame] of points [first, first + m), position against frame (m ≥ 2).
Eigen::Vector2d slope(const std::vector<TrackPoint>& pts, size_t first, size_t m) {
    double fm = 0;
    Eigen::Vector2d pm = Eigen::Vector2d::Zero();
    for (size_t k = first; k < first + m; ++k) {
        fm += pts[k].frame;
        pm += Eigen::Vector2d(pts[k].u, pts[k].v);
    }
    fm /= double(m);
    pm /= double(m);
    double sff = 0;
    Eigen::Vector2d sfp = Eigen::Vector2d::Zero();
    for (size_t k = first; k < first + m; ++k) {
        const double df = pts[k].frame - fm;
        sff += df * df;
        sfp += df * (Eigen::Vector2d(pts[k].u, pts[k].v) - pm);
    }
    return sfp / sff;
}

}  // namespace

Eigen::Vector2d TrackLinker::predict(const ImageTrack& t, int frame, bool& hasVelocity) const {
    const TrackPoint& last = t.points.back();
    const Eigen::Vector2d p(last.u, last.v);
    hasVelocity = t.points.size() >= 2;
    if (!hasVelocity) return p;
    const size_t m = std::min<size_t>(4, t.points.size());  // the last up to four points
    return p + slope(t.points, t.points.size() - m, m) * double(frame - last.frame);
}

void TrackLinker::closeGaps() {
    if (o_.bridgeGap <= 0) return;
    const size_t n = tracks_.size();
    // Tracks by the frame they start in, so an ending track looks only at the next bridgeGap frames.
    std::vector<std::vector<size_t>> startingAt(size_t(std::max(frame_, 1)));
    for (size_t b = 0; b < n; ++b) startingAt[size_t(tracks_[b].track.points.front().frame)].push_back(b);
    std::vector<std::tuple<double, size_t, size_t>> pairs;  // (distance², earlier, later)
    for (size_t a = 0; a < n; ++a) {
        const std::vector<TrackPoint>& pa = tracks_[a].track.points;
        if (pa.size() < 2) continue;
        const size_t ma = std::min<size_t>(4, pa.size());
        const Eigen::Vector2d va = slope(pa, pa.size() - ma, ma);
        const Eigen::Vector2d ea(pa.back().u, pa.back().v);
        for (int g = 1; g <= o_.bridgeGap && pa.back().frame + g < frame_; ++g)
        for (size_t b : startingAt[size_t(pa.back().frame + g)]) {
            const std::vector<TrackPoint>& pb = tracks_[b].track.points;
            const int gap = g;
            if (pb.size() < 2) continue;
            const Eigen::Vector2d pred = ea + va * double(gap);
            const double d2 = (Eigen::Vector2d(pb.front().u, pb.front().v) - pred).squaredNorm();
            const double r = o_.gate + o_.bridgeGrowth * gap;
            if (d2 > r * r) continue;
            const size_t mb = std::min<size_t>(4, pb.size());
            if ((slope(pb, 0, mb) - va).norm() > o_.gate) continue;
            pairs.emplace_back(d2, a, b);
        }
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<long> next(n, -1), prev(n, -1);
    for (const auto& [d2, a, b] : pairs) {
        if (next[a] >= 0 || prev[b] >= 0) continue;
        next[a] = long(b);
        prev[b] = long(a);
    }
    // Chains in order of their first fragment's birth; fragments are ordered in time, so no cycles.
    std::vector<Open> joined;
    for (size_t a = 0; a < n; ++a) {
        if (prev[a] >= 0) continue;
        Open o;
        o.track.id = int(joined.size());
        for (long c = long(a); c >= 0; c = next[size_t(c)])
            for (const TrackPoint& p : tracks_[size_t(c)].track.points) o.track.points.push_back(p);
        joined.push_back(std::move(o));
    }
    tracks_ = std::move(joined);
}

void TrackLinker::add(const std::vector<Detection>& det) {
    const int k = frame_++;
    // Close tracks whose gap got too long.
    std::vector<size_t> stillOpen;
    for (size_t i : open_) {
        if (k - tracks_[i].track.points.back().frame > o_.maxGap + 1) tracks_[i].closed = true;
        else stillOpen.push_back(i);
    }
    open_ = std::move(stillOpen);

    // Detections bucketed in square cells of the gate's size, sorted by cell: a query visits only the
    // cells its radius reaches (the pairs found, and so the links, are the same as with a full scan).
    const double cell = std::max(1.0, o_.gate);
    auto cellOf = [&](double x) { return static_cast<long long>(std::floor(x / cell)); };
    auto key = [](long long cx, long long cy) { return cy * 4294967296LL + cx; };  // row-major, |cx| < 2^31
    std::vector<std::pair<long long, size_t>> grid;
    grid.reserve(det.size());
    for (size_t j = 0; j < det.size(); ++j) grid.emplace_back(key(cellOf(det[j].u), cellOf(det[j].v)), j);
    std::sort(grid.begin(), grid.end());

    std::vector<char> taken(det.size(), 0);
    std::vector<char> matched(open_.size(), 0);
    for (int phase = 0; phase < 2; ++phase) {
        // (distance², open-track slot, detection)
        std::vector<std::tuple<double, size_t, size_t>> pairs;
        for (size_t s = 0; s < open_.size(); ++s) {
            const ImageTrack& t = tracks_[open_[s]].track;
            bool hasVelocity = false;
            const Eigen::Vector2d p = predict(t, k, hasVelocity);
            if (hasVelocity != (phase == 0)) continue;
            const double r = hasVelocity ? o_.gate : o_.maxStep * double(k - t.points.back().frame);
            const long long x0 = cellOf(p.x() - r), x1 = cellOf(p.x() + r);
            const long long y0 = cellOf(p.y() - r), y1 = cellOf(p.y() + r);
            for (long long cy = y0; cy <= y1; ++cy) {
                auto it = std::lower_bound(grid.begin(), grid.end(), std::make_pair(key(x0, cy), size_t(0)));
                for (; it != grid.end() && it->first <= key(x1, cy); ++it) {
                    const size_t j = it->second;
                    if (taken[j]) continue;
                    const double d2 = (Eigen::Vector2d(det[j].u, det[j].v) - p).squaredNorm();
                    if (d2 <= r * r) pairs.emplace_back(d2, s, j);
                }
            }
        }
        std::sort(pairs.begin(), pairs.end());
        for (const auto& [d2, s, j] : pairs) {
            if (matched[s] || taken[j]) continue;
            matched[s] = 1;
            taken[j] = 1;
            tracks_[open_[s]].track.points.push_back({k, det[j].u, det[j].v, det[j].area});
        }
    }
    for (size_t j = 0; j < det.size(); ++j) {
        if (taken[j]) continue;
        Open o;
        o.track.id = int(tracks_.size());
        o.track.points.push_back({k, det[j].u, det[j].v, det[j].area});
        open_.push_back(tracks_.size());
        tracks_.push_back(std::move(o));
    }
}

std::vector<ImageTrack> TrackLinker::finish() {
    closeGaps();
    std::vector<ImageTrack> out;
    for (Open& o : tracks_) {
        if (int(o.track.points.size()) < o_.minLength) continue;
        ImageTrack t = std::move(o.track);
        t.id = int(out.size());
        out.push_back(std::move(t));
    }
    tracks_.clear();
    open_.clear();
    return out;
}

}  // namespace rasp
