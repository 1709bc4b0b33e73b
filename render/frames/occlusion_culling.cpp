#include "render/frames/occlusion_culling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rasp {

namespace {

constexpr int kTile = 2;                 ///< tile side [px]; 1 culls little more and costs more CPU, 4 culls less
constexpr double kCoverFraction = 0.97;  ///< occluder disc radius / (f r/d); any value < 1 is exact
constexpr double kDepthMargin = 1e-5;    ///< relative margin of the hidden test
/// Largest tan θ · tan α for which a sphere takes part (θ + α well below 90°; beyond it the outline
/// formulas degenerate and the sphere is simply drawn).
constexpr double kMaxTanProduct = 0.8;

/// Where a sphere (centre c in the camera frame, radius r, d = |c|) appears, in pixels.
/// Its outline is the section of the tangent cone (half-angle α, sin α = r/d, axis at angle θ to the
/// optical axis): an ellipse centred at radial distance ρ = f (tan(θ+α) + tan(θ−α))/2 from the principal
/// point, semi-major axis a = f sinα cosα/(cos²θ − sin²α) = f r √(d² − r²)/(z² − r²) along the radial
/// line and semi-minor b ≤ a. The projected centre p_c is where rays hit the sphere: every image point
/// within f r/d of it (times kCoverFraction) sees the sphere (header, "covers").
struct SphereFootprint {
    double uc, vc;        ///< projected centre [px]
    double ue, ve;        ///< centre of the outline ellipse [px]
    double outerRadius;   ///< a + 1 px: the disc about (ue, ve) holds every pixel of the outline
    double innerRadius;   ///< kCoverFraction · f r/d: every pixel centre within it about (uc, vc) is covered
};

bool footprint(const PinholeCamera& cam, const Vec3& c, double r, SphereFootprint& out) {
    const double f = cam.fy;  // fx = fy (square pixels)
    const double z = c.z(), d2 = c.squaredNorm(), r2 = r * r;
    const double q = std::hypot(c.x(), c.y());
    const double tanTheta = q / z, tanAlpha = r / std::sqrt(d2 - r2);
    // z² > 1.0004 r² keeps occluders among the spheres the renderer draws (it skips |c| ≤ 1.0001 r).
    if (tanTheta * tanAlpha > kMaxTanProduct || z * z <= 1.0004 * r2) return false;
    const double tPlus = (tanTheta + tanAlpha) / (1.0 - tanTheta * tanAlpha);
    const double tMinus = (tanTheta - tanAlpha) / (1.0 + tanTheta * tanAlpha);
    const double rho = 0.5 * f * (tPlus + tMinus);
    const double ex = q > 0.0 ? c.x() / q : 0.0, ey = q > 0.0 ? c.y() / q : 0.0;
    out.uc = cam.fx * c.x() / z + cam.cx;
    out.vc = cam.fy * c.y() / z + cam.cy;
    out.ue = cam.cx + rho * ex;
    out.ve = cam.cy + rho * ey;
    out.outerRadius = f * r * std::sqrt(d2 - r2) / (z * z - r2) + 1.0;
    out.innerRadius = kCoverFraction * f * r / std::sqrt(d2);
    return true;
}

}  // namespace

std::vector<uint8_t> findHiddenSpheres(const PinholeCamera& cam, const std::vector<Vec3>& centersCam,
                                       const std::vector<double>& radii) {
    const size_t n = centersCam.size();
    std::vector<uint8_t> hidden(n, 0);
    // (near depth z − r, index), nearest first; ties by index, so the order is fully determined.
    std::vector<std::pair<double, uint32_t>> order;
    order.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const Vec3& c = centersCam[i];
        const double r = radii[i];
        if (r > 0.0 && std::isfinite(r) && c.allFinite() && c.z() > r)
            order.emplace_back(c.z() - r, static_cast<uint32_t>(i));
    }
    std::sort(order.begin(), order.end());

    const int tilesX = (cam.width + kTile - 1) / kTile, tilesY = (cam.height + kTile - 1) / kTile;
    // Floats: 1 MB at 1280 × 800 instead of 2 (cache); the rounding (6e-8 relative) is far inside
    // kDepthMargin.
    std::vector<float> tileFar(static_cast<size_t>(tilesX) * tilesY, std::numeric_limits<float>::infinity());
    auto clampInt = [](double x, int lo, int hi) {
        return x < lo ? lo : x > hi ? hi : static_cast<int>(x);
    };

    for (const auto& [nearBound, i] : order) {
        const Vec3& c = centersCam[i];
        const double r = radii[i];
        SphereFootprint fp;
        if (!footprint(cam, c, r, fp)) continue;  // drawn, and not an occluder
        // Pixel centres (integers) the outline can reach, clipped to the image.
        const double R = fp.outerRadius;
        const int i0 = clampInt(std::ceil(fp.ue - R), 0, cam.width);
        const int i1 = clampInt(std::floor(fp.ue + R), -1, cam.width - 1);
        const int j0 = clampInt(std::ceil(fp.ve - R), 0, cam.height);
        const int j1 = clampInt(std::floor(fp.ve + R), -1, cam.height - 1);
        if (i0 > i1 || j0 > j1) {  // outside the image: no pixel centre to draw
            hidden[i] = 1;
            continue;
        }
        // Hidden if every tile that meets the outline disc is covered by nearer spheres.
        const double limit = nearBound / (1.0 + kDepthMargin);
        bool covered = true;
        for (int ty = j0 / kTile; ty <= j1 / kTile && covered; ++ty) {
            const double qy = std::clamp(fp.ve, double(ty * kTile), double(ty * kTile + kTile - 1)) - fp.ve;
            for (int tx = i0 / kTile; tx <= i1 / kTile; ++tx) {
                const double qx = std::clamp(fp.ue, double(tx * kTile), double(tx * kTile + kTile - 1)) - fp.ue;
                if (qx * qx + qy * qy > R * R) continue;  // tile outside the disc
                if (!(tileFar[static_cast<size_t>(ty) * tilesX + tx] < limit)) {
                    covered = false;
                    break;
                }
            }
        }
        if (covered) {
            hidden[i] = 1;
            continue;
        }
        // Drawn: mark the tiles whose four corner pixel centres lie in the inner disc.
        const double rho = fp.innerRadius;
        if (rho < 0.5 * kTile) continue;  // too small to cover a whole tile
        const float farBound = static_cast<float>(c.z() + r);
        const int tx0 = clampInt(std::floor((fp.uc - rho) / kTile), 0, tilesX - 1);
        const int tx1 = clampInt(std::floor((fp.uc + rho) / kTile), 0, tilesX - 1);
        const int ty0 = clampInt(std::floor((fp.vc - rho) / kTile), 0, tilesY - 1);
        const int ty1 = clampInt(std::floor((fp.vc + rho) / kTile), 0, tilesY - 1);
        for (int ty = ty0; ty <= ty1; ++ty) {
            const double ya = ty * kTile - fp.vc, yb = std::min(ty * kTile + kTile - 1, cam.height - 1) - fp.vc;
            const double dy2 = std::max(ya * ya, yb * yb);
            for (int tx = tx0; tx <= tx1; ++tx) {
                const double xa = tx * kTile - fp.uc, xb = std::min(tx * kTile + kTile - 1, cam.width - 1) - fp.uc;
                if (std::max(xa * xa, xb * xb) + dy2 <= rho * rho) {  // farthest corner inside
                    float& t = tileFar[static_cast<size_t>(ty) * tilesX + tx];
                    t = std::min(t, farBound);
                }
            }
        }
    }
    return hidden;
}

}  // namespace rasp
