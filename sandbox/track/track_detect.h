#pragma once
// Particle detection in one frame with sub-pixel centroids, after Crocker & Grier (1996), "Methods of
// digital video microscopy for colloidal studies", J. Colloid Interface Sci. 179:298–310, the method that
// trackpy and TrackMate's LoG/DoG detectors build on:
//
//   1. background subtraction: d = I − B for bright particles on a dark background, B − I for dark ones,
//      |I − B| for particles that are brighter than one part of the background and darker than another
//      (cuttings over a bright cutter and over a dark wall), B the per-pixel median of frames spread over the clip (BackgroundModel), so that what
//      does not move (bed, cutters, walls) is not detected;
//   2. threshold with hysteresis: a particle is a connected (8-neighbour) set of pixels with d > T/2
//      that contains at least one pixel with d > T. T = k σ, σ the noise of d estimated per frame from
//      the median absolute deviation (σ = 1.4826 MAD, robust to the particles, which cover a minority of
//      the pixels), unless an absolute threshold is given. The lower half threshold keeps the dim rim of a
//      sphere and the faint ends of a motion-blurred streak in the centroid, which would otherwise be
//      biased towards the bright core;
//   3. overlapping particles: Crocker & Grier locate particles at local maxima of the smoothed image
//      separated by more than a window w; a component with several such maxima is split by assigning each
//      of its pixels to the nearest maximum (a Voronoi split of the blob);
//   4. particles cut by the image border are dropped (their centroid is biased inwards), as trackpy does
//      with features closer to the edge than their radius;
//   5. sub-pixel centroid: the intensity-weighted mean (Σ d·u / Σ d, Crocker & Grier eq. 5 with the
//      background removed) over the particle's pixels. For a uniformly lit disc this is unbiased; for our
//      shaded spheres the residual is below 0.2 px (render/README.md measures the rendered centroid).
//
// Rejected: a Gaussian fit per particle (better for diffraction-limited spots, but our particles are
// resolved discs 5–20 px across that a Gaussian does not model, and it costs an iterative solve each).
#include <cstdint>
#include <vector>

#include "sandbox/track/gray_frame.h"

namespace rasp {

/// Detection settings. Pixel units.
struct DetectOptions {
    double threshold = 0;        ///< absolute threshold T on d [grey levels]; 0 = sigmaFactor · σ (per frame)
    double sigmaFactor = 6;      ///< k in T = k σ [-]
    double minThreshold = 4;     ///< lower bound on an automatic T [grey levels] (noise-free renders have σ ≈ 0)
    int minArea = 3;             ///< smaller components are noise [px]
    double separation = 0;       ///< w: maxima closer than this are one particle [px]; 0 = no splitting
    enum class Polarity { Bright, Dark, Both };
    Polarity polarity = Polarity::Bright;  ///< particles brighter than the background, darker, or either
    /// Region of interest: only pixels with roi[0] ≤ column < roi[2] and roi[1] ≤ row < roi[3] are
    /// searched (e.g. to leave out a rotating cutter or a time stamp, which a median background does not
    /// remove). The border test (rejectEdge) then applies to the region's border. Default: whole image.
    int roi[4] = {0, 0, 1 << 30, 1 << 30};
    bool rejectEdge = true;      ///< drop components touching the image border: a particle partly outside
                                 ///< the frame has a biased centroid (what is cut off is missing), which
                                 ///< would bias the velocity of every track entering or leaving the view
};

/// One detected particle.
struct Detection {
    double u = 0, v = 0;  ///< intensity-weighted centroid [px] (pixel centres at integers)
    int area = 0;         ///< pixels assigned to it [px]
    double mass = 0;      ///< Σ d over them [grey levels · px]
    double peak = 0;      ///< max d [grey levels]
};

/// Per-pixel median of sample frames: the static scene.
class BackgroundModel {
public:
    /// Keeps at most `maxFrames` (odd, ≥ 1) evenly spread frames of a clip of unknown length: every frame
    /// is offered; when the buffer is full every other kept frame is dropped and the stride doubles.
    explicit BackgroundModel(int maxFrames = 31) : maxFrames_(maxFrames) {}
    void offer(const GrayFrame& f);
    /// The median image (floats, same size). Throws std::logic_error if no frame was offered.
    std::vector<float> median() const;
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int maxFrames_;
    long long offered_ = 0;
    long long stride_ = 1;
    int width_ = 0, height_ = 0;
    std::vector<GrayFrame> kept_;
};

/// Result of one frame, with the noise level used.
struct FrameDetections {
    std::vector<Detection> particles;  ///< in scan order of their first pixel (deterministic)
    double sigma = 0;                  ///< noise σ of d [grey levels]
    double threshold = 0;              ///< T used [grey levels]
};

/// Detects particles in `frame` against `background` (width · height floats). Throws
/// std::invalid_argument for mismatched sizes.
FrameDetections detectParticles(const GrayFrame& frame, const std::vector<float>& background, const DetectOptions& o);

}  // namespace rasp
