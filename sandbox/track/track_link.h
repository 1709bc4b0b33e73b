#pragma once
// Linking detections into tracks across frames: motion-predicted nearest neighbour with a gating
// distance, in the image (pixels, frame index).
//
// Per frame k:
//   1. every open track predicts where it is: p̂ = p_last + v̂ (k − k_last), v̂ the least-squares slope of
//      its last (up to) four points (px/frame). A track seen once has no velocity yet;
//   2. established tracks (≥ 2 points) take detections within `gate` px of p̂, young tracks (1 point)
//      detections within `maxStep` px · (k − k_last) of their point; in both groups the pairs are
//      assigned greedily in order of increasing distance (ties by track, then detection index, so the
//      result is deterministic), established tracks first so that a new-born track cannot steal a
//      detection that continues a known path;
//   3. unassigned detections start tracks (appearing particles); a track not continued for more than
//      `maxGap` frames ends (disappearing particles). A gap is bridged when the track is picked up again
//      within maxGap frames near its prediction — the usual case when two particles cross and their
//      images merge into one detection for a few frames: one track takes the merged blob, the other
//      coasts on its prediction and is continued after the crossing.
//
// At the end (finish), gap closing as TrackMate's second LAP step does it: a track that ended is joined
// to one that starts later (within `bridgeGap` frames) if the later one's first point lies within
// gate + bridgeGrowth · gap px of the earlier one's prediction and their velocities differ by less than
// `gate` px/frame. This mends the breaks of a dense flow, where a particle hidden behind a nearer one
// for longer than maxGap, or a merged blob that pulled its centroid outside the gate, would otherwise
// cut one particle's path into pieces. Candidate joins are taken greedily by distance, each end and each
// start at most once.
//
// Motion prediction is what makes crossings work: two particles that approach in the image are each
// closest to their own prediction, though possibly not to their own last position (the gating distance
// then only has to cover the prediction error, not the displacement per frame). Greedy assignment was
// preferred over an optimal (Hungarian / LAP) one as in TrackMate's LAP tracker: with a gate smaller than
// half the typical spacing both give the same links, and greedy is O(pairs log pairs) and simpler.
#include <vector>

#include <Eigen/Core>

#include "sandbox/track/track_detect.h"

namespace rasp {

/// Linking settings, image units.
struct LinkOptions {
    double gate = 3.0;      ///< max distance from the prediction for an established track [px]
    double maxStep = 20.0;  ///< max displacement per frame of a track's second point [px/frame]
    int maxGap = 2;         ///< frames a track may go undetected and still be continued
    int minLength = 3;      ///< tracks with fewer points are dropped from the result
    int bridgeGap = 10;     ///< gap closing: max frames between a track's end and another's start; 0 = off
    double bridgeGrowth = 0.5;  ///< gap closing: gate growth per frame of gap [px/frame]
};

struct TrackPoint {
    int frame = 0;        ///< frame index
    double u = 0, v = 0;  ///< [px]
    int area = 0;         ///< [px]
};

struct ImageTrack {
    int id = 0;                       ///< in order of birth (0, 1, … after dropping short tracks)
    std::vector<TrackPoint> points;   ///< increasing frame (gaps possible)
};

/// Links detections frame by frame. Call add() for frames 0, 1, 2, … in order, then finish().
class TrackLinker {
public:
    explicit TrackLinker(const LinkOptions& o) : o_(o) {}
    void add(const std::vector<Detection>& frameDetections);
    /// All tracks with at least minLength points, renumbered in order of birth.
    std::vector<ImageTrack> finish();
    int framesAdded() const { return frame_; }

private:
    struct Open {
        ImageTrack track;
        bool closed = false;
    };
    Eigen::Vector2d predict(const ImageTrack& t, int frame, bool& hasVelocity) const;
    void closeGaps();
    LinkOptions o_;
    int frame_ = 0;
    std::vector<Open> tracks_;
    std::vector<size_t> open_;  ///< indices into tracks_ of tracks not yet closed
};

}  // namespace rasp
