#include "sandbox/track_link.h"

#include <algorithm>
#include <tuple>

namespace rasp {

Eigen::Vector2d TrackLinker::predict(const ImageTrack& t, int frame, bool& hasVelocity) const {
    const TrackPoint& last = t.points.back();
    const Eigen::Vector2d p(last.u, last.v);
    hasVelocity = t.points.size() >= 2;
    if (!hasVelocity) return p;
    // Least-squares slope of the last up to four points, position against frame.
    const size_t m = std::min<size_t>(4, t.points.size());
    double fm = 0;
    Eigen::Vector2d pm = Eigen::Vector2d::Zero();
    for (size_t k = t.points.size() - m; k < t.points.size(); ++k) {
        fm += t.points[k].frame;
        pm += Eigen::Vector2d(t.points[k].u, t.points[k].v);
    }
    fm /= double(m);
    pm /= double(m);
    double sff = 0;
    Eigen::Vector2d sfp = Eigen::Vector2d::Zero();
    for (size_t k = t.points.size() - m; k < t.points.size(); ++k) {
        const double df = t.points[k].frame - fm;
        sff += df * df;
        sfp += df * (Eigen::Vector2d(t.points[k].u, t.points[k].v) - pm);
    }
    const Eigen::Vector2d vel = sfp / sff;  // [px/frame]
    return p + vel * double(frame - last.frame);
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
            for (size_t j = 0; j < det.size(); ++j) {
                if (taken[j]) continue;
                const double d2 = (Eigen::Vector2d(det[j].u, det[j].v) - p).squaredNorm();
                if (d2 <= r * r) pairs.emplace_back(d2, s, j);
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
