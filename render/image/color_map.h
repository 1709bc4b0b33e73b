#pragma once
// Colours of particles in rendered frames: a continuous map for speed (viridis), a categorical palette for
// ids, or one fixed colour. 8-bit sRGB-encoded values as they go into the PNG; no gamma handling anywhere
// in render/ (shading is applied to these values directly, which is what a simple viewer does too).
#include <cstdint>

namespace rasp {

/// One 8-bit RGB colour (3 bytes).
struct Rgb8 {
    uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb8& o) const { return r == o.r && g == o.g && b == o.b; }
    bool operator!=(const Rgb8& o) const { return !(*this == o); }
};

/// Viridis at s ∈ [0, 1] (clamped; NaN maps to 0): piecewise-linear through 33 anchors, entries
/// 0, 8, …, 248, 255 of the 256-entry table published with matplotlib's viridis (mpl-colormaps by
/// N. J. Smith, S. van der Walt and E. Firing, 2015, CC0; `_viridis_data`). Largest deviation from the
/// full table: 1.7/255 per channel.
Rgb8 viridis(double s);

/// A colour per particle id from the ten-colour "tab10" palette (Tableau 10, matplotlib's default
/// category cycle), chosen by a hash of the id so that neighbouring ids (fills are numbered in spatial
/// order) do not form stripes. The same id always gets the same colour.
Rgb8 idColor(uint64_t id);

enum class ColorBy { Speed, Id, Fixed };

/// How particles are coloured in a frame.
struct ParticleColoring {
    ColorBy mode = ColorBy::Speed;
    Rgb8 fixed{200, 200, 200};  ///< colour for ColorBy::Fixed
    double speedMin = 0.0;      ///< speed at the bottom of the colour bar [m/s]
    double speedMax = 5.0;      ///< speed at the top of the colour bar [m/s]; speeds outside are clamped
};

/// Colour of one particle under `c`: viridis((speed − speedMin)/(speedMax − speedMin)), idColor(id) or
/// the fixed colour. `speed` [m/s] is only read for ColorBy::Speed.
Rgb8 particleColor(const ParticleColoring& c, uint64_t id, double speed);

}  // namespace rasp
