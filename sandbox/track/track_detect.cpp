#include "sandbox/track/track_detect.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rasp {

void BackgroundModel::offer(const GrayFrame& f) {
    if (offered_ == 0) {
        width_ = f.width;
        height_ = f.height;
    } else if (f.width != width_ || f.height != height_) {
        throw std::invalid_argument("background: frames of different sizes");
    }
    if (offered_++ % stride_ != 0) return;
    kept_.push_back(f);
    if (int(kept_.size()) > maxFrames_) {
        // Keep frames 0, 2, 4, … (offsets 0, 2·stride, …): still evenly spread, stride doubles.
        std::vector<GrayFrame> half;
        for (size_t k = 0; k < kept_.size(); k += 2) half.push_back(std::move(kept_[k]));
        kept_ = std::move(half);
        stride_ *= 2;
    }
}

std::vector<float> BackgroundModel::median() const {
    if (kept_.empty()) throw std::logic_error("background: no frames");
    const size_t n = size_t(width_) * height_;
    const size_t m = kept_.size();
    std::vector<float> out(n);
    std::vector<uint8_t> column(m);
    for (size_t p = 0; p < n; ++p) {
        for (size_t k = 0; k < m; ++k) column[k] = kept_[k].pixels[p];
        std::nth_element(column.begin(), column.begin() + m / 2, column.end());
        float med = column[m / 2];
        if (m % 2 == 0) {  // even count: mean of the two middle values
            const uint8_t lower = *std::max_element(column.begin(), column.begin() + m / 2);
            med = 0.5f * (med + lower);
        }
        out[p] = med;
    }
    return out;
}

namespace {
/// The searched region: columns i0 .. i1-1, rows j0 .. j1-1.
struct Roi {
    int i0, j0, i1, j1;
};

/// Fills d (the signal of the polarity) inside the region and returns the noise σ of d: from the median
/// absolute deviation of I − B in the region, on a histogram of |I − B| in 1/4 grey-level bins.
double signalAndNoise(const GrayFrame& frame, const std::vector<float>& background, const DetectOptions& o,
                      const Roi& roi, std::vector<float>& d) {
    const int W = frame.width;
    std::vector<size_t> hist(4 * 256 + 1, 0);
    size_t inRoi = 0;
    for (int j = roi.j0; j < roi.j1; ++j)
        for (int i = roi.i0; i < roi.i1; ++i) {
            const size_t p = size_t(j) * W + i;
            const float diff = float(frame.pixels[p]) - background[p];
            d[p] = o.polarity == DetectOptions::Polarity::Bright ? diff
                   : o.polarity == DetectOptions::Polarity::Dark ? -diff
                                                                  : std::abs(diff);
            ++hist[size_t(std::min(int(hist.size()) - 1, int(std::lround(std::abs(diff) * 4.0f))))];
            ++inRoi;
        }
    size_t acc = 0, b = 0;
    for (; b < hist.size(); ++b) {
        acc += hist[b];
        if (2 * acc >= inRoi) break;
    }
    // 1.4826 · MAD estimates σ of a Gaussian (Rousseeuw & Croux 1993, JASA 88:1273).
    return 1.4826 * (double(b) / 4.0);
}

/// 3 × 3 box mean of d (separable; the border uses the pixels inside the image), for the maxima.
std::vector<float> boxMean3(const std::vector<float>& d, int W, int H) {
    const size_t n = size_t(W) * H;
    std::vector<float> rows(n), smooth(n);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            const size_t p = size_t(j) * W + i;
            float s = d[p];
            int c = 1;
            if (i > 0) { s += d[p - 1]; ++c; }
            if (i + 1 < W) { s += d[p + 1]; ++c; }
            rows[p] = s / float(c);
        }
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            const size_t p = size_t(j) * W + i;
            float s = rows[p];
            int c = 1;
            if (j > 0) { s += rows[p - W]; ++c; }
            if (j + 1 < H) { s += rows[p + W]; ++c; }
            smooth[p] = s / float(c);
        }
    return smooth;
}

/// What the flood fill found of a component besides its pixels.
struct Component {
    float peak = 0;     ///< max d
    bool edge = false;  ///< touches the region's border
};

/// Labels `id` on the 8-connected pixels with d > low reached from seed, listing them in pixels (fill
/// order); stack is scratch.
Component floodFill(const std::vector<float>& d, int W, int H, const Roi& roi, size_t seed, int id, float low,
                    std::vector<int>& label, std::vector<int>& stack, std::vector<int>& pixels) {
    Component c;
    pixels.clear();
    stack.assign(1, int(seed));
    label[seed] = id;
    while (!stack.empty()) {
        const int p = stack.back();
        stack.pop_back();
        pixels.push_back(p);
        c.peak = std::max(c.peak, d[p]);
        const int i = p % W, j = p / W;
        c.edge = c.edge || i == roi.i0 || j == roi.j0 || i == roi.i1 - 1 || j == roi.j1 - 1;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int ii = i + di, jj = j + dj;
                if (ii < 0 || jj < 0 || ii >= W || jj >= H) continue;
                const int q = jj * W + ii;
                if (label[q] < 0 && d[q] > low) {
                    label[q] = id;
                    stack.push_back(q);
                }
            }
    }
    return c;
}

/// Local maxima of the 3 × 3 box-smoothed d within the component `id` (pixels in scan order), at least
/// w = ceil(separation) apart.
std::vector<int> localMaxima(const std::vector<int>& pixels, const std::vector<float>& smooth,
                             const std::vector<int>& label, int id, int W, int H, int w, double separation,
                             float low) {
    std::vector<int> maxima;
    for (size_t k = 0; k < pixels.size(); ++k) {
        const int p = pixels[k];
        const float s = smooth[size_t(p)];
        if (!(s > low)) continue;
        const int i = p % W, j = p / W;
        bool isMax = true;
        // Cheap test first: a maximum within w is also one within its 8 neighbours.
        for (int dj = -1; dj <= 1 && isMax; ++dj)
            for (int di = -1; di <= 1 && isMax; ++di) {
                const int ii = i + di, jj = j + dj;
                if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii >= W || jj >= H) continue;
                const int q = jj * W + ii;
                if (label[q] == id && (smooth[size_t(q)] > s || (smooth[size_t(q)] == s && q < p))) isMax = false;
            }
        for (int dj = -w; dj <= w && isMax; ++dj)
            for (int di = -w; di <= w && isMax; ++di) {
                if ((di == 0 && dj == 0) || di * di + dj * dj > separation * separation) continue;
                const int ii = i + di, jj = j + dj;
                if (ii < 0 || jj < 0 || ii >= W || jj >= H) continue;
                const int q = jj * W + ii;
                if (label[q] != id) continue;
                const float sq = smooth[size_t(q)];
                // Ties go to the pixel first in scan order, so a plateau gives one maximum.
                if (sq > s || (sq == s && q < p)) isMax = false;
            }
        if (isMax) maxima.push_back(p);
    }
    return maxima;
}

/// A component that is one particle: the centroid over all its pixels.
Detection wholeComponent(const std::vector<int>& pixels, const std::vector<float>& d, int W, float peak) {
    Detection det;
    double su = 0, sv = 0, sw = 0;
    for (int p : pixels) {
        su += double(d[p]) * (p % W);
        sv += double(d[p]) * (p / W);
        sw += d[p];
    }
    det.u = su / sw;
    det.v = sv / sw;
    det.area = int(pixels.size());
    det.mass = sw;
    det.peak = peak;
    return det;
}

/// Nearest maximum by a ring search on a grid of the maxima (a big blob, e.g. a moving bed, can
/// hold thousands): same result as a full scan, ties to the lowest maximum index.
class MaximaGrid {
public:
    MaximaGrid(const std::vector<int>& pixels, const std::vector<int>& maxima, int W, int H, int w)
        : maxima_(maxima), W_(W) {
        bi0_ = W, bj0_ = H;
        int bi1 = 0, bj1 = 0;
        for (int p : pixels) {
            bi0_ = std::min(bi0_, p % W);
            bi1 = std::max(bi1, p % W);
            bj0_ = std::min(bj0_, p / W);
            bj1 = std::max(bj1, p / W);
        }
        S_ = std::max(4, 2 * w);  // cell size [px]
        gw_ = (bi1 - bi0_) / S_ + 1;
        gh_ = (bj1 - bj0_) / S_ + 1;
        cells_.resize(size_t(gw_) * gh_);
        for (size_t m = 0; m < maxima.size(); ++m)
            cells_[size_t((maxima[m] / W - bj0_) / S_) * gw_ + size_t((maxima[m] % W - bi0_) / S_)].push_back(m);
    }

    /// The index of the maximum nearest pixel (i, j), its squared distance in bestD.
    size_t nearest(int i, int j, long long& bestD) const {
        const int W = W_, S = S_, gw = gw_, gh = gh_;
        const int ci = (i - bi0_) / S, cj = (j - bj0_) / S;
        size_t best = 0;
        bestD = -1;
        for (int r = 0; r <= std::max(gw, gh); ++r) {
            for (int cy = cj - r; cy <= cj + r; ++cy) {
                if (cy < 0 || cy >= gh) continue;
                const bool rowEdge = cy == cj - r || cy == cj + r;
                for (int cx = ci - r; cx <= ci + r; cx += (rowEdge || r == 0) ? 1 : 2 * r) {
                    if (cx < 0 || cx >= gw) continue;
                    for (size_t m : cells_[size_t(cy) * gw + size_t(cx)]) {
                        const long long di = i - maxima_[m] % W, dj = j - maxima_[m] / W;
                        const long long dd = di * di + dj * dj;
                        if (bestD < 0 || dd < bestD || (dd == bestD && m < best)) {
                            bestD = dd;
                            best = m;
                        }
                    }
                }
            }
            // Cells of ring r + 1 are at least r · S px away.
            if (bestD >= 0 && bestD <= (long long)(r) * S * (long long)(r) * S) break;
        }
        return best;
    }

private:
    const std::vector<int>& maxima_;
    int W_, bi0_, bj0_, S_, gw_, gh_;
    std::vector<std::vector<size_t>> cells_;
};

/// Splits a component between its maxima and appends the parts of at least minArea px to out.
/// Each pixel goes to its nearest maximum (a Voronoi split), and the centroid of a part uses only its
/// pixels within a disc about the maximum that does not reach the bisector to the nearest other maximum
/// (radius half their distance). Symmetric about the maximum, that disc does not pull the centroid
/// towards the neighbour as the Voronoi cell's straight cut would (Crocker & Grier also take the
/// centroid over a circular mask about the maximum).
void splitAtMaxima(const std::vector<int>& pixels, const std::vector<int>& maxima, const std::vector<float>& d,
                   int W, int H, int w, int minArea, std::vector<Detection>& out) {
    std::vector<Detection> parts(maxima.size());
    std::vector<double> su(maxima.size(), 0), sv(maxima.size(), 0), r2(maxima.size(), 1e300);
    for (size_t m = 0; m < maxima.size(); ++m)
        for (size_t m2 = 0; m2 < maxima.size(); ++m2) {
            if (m2 == m) continue;
            const double di = maxima[m] % W - maxima[m2] % W, dj = maxima[m] / W - maxima[m2] / W;
            r2[m] = std::min(r2[m], 0.25 * (di * di + dj * dj));
        }
    const MaximaGrid grid(pixels, maxima, W, H, w);
    for (int p : pixels) {
        const int i = p % W, j = p / W;
        long long bestD = -1;
        const size_t best = grid.nearest(i, j, bestD);
        parts[best].area += 1;
        parts[best].peak = std::max(parts[best].peak, double(d[p]));
        if (double(bestD) > r2[best]) continue;
        su[best] += double(d[p]) * i;
        sv[best] += double(d[p]) * j;
        parts[best].mass += d[p];
    }
    for (size_t m = 0; m < parts.size(); ++m) {
        if (parts[m].area < minArea || !(parts[m].mass > 0)) continue;
        parts[m].u = su[m] / parts[m].mass;
        parts[m].v = sv[m] / parts[m].mass;
        out.push_back(parts[m]);
    }
}
}  // namespace

FrameDetections detectParticles(const GrayFrame& frame, const std::vector<float>& background, const DetectOptions& o) {
    const int W = frame.width, H = frame.height;
    const size_t n = size_t(W) * H;
    if (background.size() != n || frame.pixels.size() != n)
        throw std::invalid_argument("detectParticles: frame and background sizes differ");
    const int i0 = std::max(0, o.roi[0]), j0 = std::max(0, o.roi[1]);
    const int i1 = std::min(W, o.roi[2]), j1 = std::min(H, o.roi[3]);
    if (i1 <= i0 || j1 <= j0) throw std::invalid_argument("detectParticles: the region of interest is empty");
    const Roi roi{i0, j0, i1, j1};
    std::vector<float> d(n, 0.0f);
    FrameDetections out;
    out.sigma = signalAndNoise(frame, background, o, roi, d);
    out.threshold = o.threshold > 0 ? o.threshold : std::max(o.minThreshold, o.sigmaFactor * out.sigma);
    const float T = float(out.threshold), low = 0.5f * T;

    std::vector<int> label(n, -1);
    std::vector<int> stack, pixels;
    int nextLabel = 0;
    const int w = int(std::ceil(o.separation));
    std::vector<float> smooth;
    if (w > 0) smooth = boxMean3(d, W, H);
    for (size_t seed = 0; seed < n; ++seed) {
        if (label[seed] >= 0 || !(d[seed] > low)) continue;
        const int id = nextLabel++;
        const Component c = floodFill(d, W, H, roi, seed, id, low, label, stack, pixels);
        if (!(c.peak > T) || int(pixels.size()) < o.minArea || (c.edge && o.rejectEdge)) continue;
        std::sort(pixels.begin(), pixels.end());  // scan order: the result does not depend on the fill order

        std::vector<int> maxima;
        if (w > 0) maxima = localMaxima(pixels, smooth, label, id, W, H, w, o.separation, low);
        if (maxima.size() <= 1) {
            out.particles.push_back(wholeComponent(pixels, d, W, c.peak));
            continue;
        }
        splitAtMaxima(pixels, maxima, d, W, H, w, o.minArea, out.particles);
    }
    return out;
}

}  // namespace rasp
