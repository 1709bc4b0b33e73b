#include "render/image/color_map.h"

#include <algorithm>
#include <cmath>

namespace rasp {

namespace {

/// (table index, r, g, b) of the 256-entry viridis table (mpl-colormaps `_viridis_data`, CC0), every 8th
/// entry plus the last.
struct ViridisAnchor {
    int index;
    double r, g, b;
};
constexpr ViridisAnchor kViridis[] = {
    {0, 0.267004, 0.004874, 0.329415},   {8, 0.277018, 0.050344, 0.375715},   {16, 0.282327, 0.094955, 0.417331},
    {24, 0.282884, 0.135920, 0.453427},  {32, 0.278826, 0.175490, 0.483397},  {40, 0.270595, 0.214069, 0.507052},
    {48, 0.258965, 0.251537, 0.524736},  {56, 0.244972, 0.287675, 0.537260},  {64, 0.229739, 0.322361, 0.545706},
    {72, 0.214298, 0.355619, 0.551184},  {80, 0.199430, 0.387607, 0.554642},  {88, 0.185556, 0.418570, 0.556753},
    {96, 0.172719, 0.448791, 0.557885},  {104, 0.160665, 0.478540, 0.558115}, {112, 0.149039, 0.508051, 0.557250},
    {120, 0.137770, 0.537492, 0.554906}, {128, 0.127568, 0.566949, 0.550556}, {136, 0.120565, 0.596422, 0.543611},
    {144, 0.120638, 0.625828, 0.533488}, {152, 0.132268, 0.655014, 0.519661}, {160, 0.157851, 0.683765, 0.501686},
    {168, 0.196571, 0.711827, 0.479221}, {176, 0.246070, 0.738910, 0.452024}, {184, 0.304148, 0.764704, 0.419943},
    {192, 0.369214, 0.788888, 0.382914}, {200, 0.440137, 0.811138, 0.340967}, {208, 0.515992, 0.831158, 0.294279},
    {216, 0.595839, 0.848717, 0.243329}, {224, 0.678489, 0.863742, 0.189503}, {232, 0.762373, 0.876424, 0.137064},
    {240, 0.845561, 0.887322, 0.099702}, {248, 0.926106, 0.897330, 0.104071}, {255, 0.993248, 0.906157, 0.143936},
};

/// Tableau 10 ("tab10" in matplotlib): #1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b #e377c2 #7f7f7f
/// #bcbd22 #17becf.
constexpr Rgb8 kTab10[] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},  {214, 39, 40},   {148, 103, 189},
                           {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};

uint8_t toByte(double x) { return static_cast<uint8_t>(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); }

/// splitmix64 finaliser (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", 2014).
uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

}  // namespace

Rgb8 viridis(double s) {
    if (!(s > 0.0)) s = 0.0;  // also NaN
    if (s > 1.0) s = 1.0;
    const double x = s * 255.0;  // position in the 256-entry table
    constexpr int n = sizeof(kViridis) / sizeof(kViridis[0]);
    int k = 0;
    while (k + 2 < n && x >= kViridis[k + 1].index) ++k;
    const ViridisAnchor& a = kViridis[k];
    const ViridisAnchor& b = kViridis[k + 1];
    const double w = (x - a.index) / (b.index - a.index);
    return {toByte(a.r + w * (b.r - a.r)), toByte(a.g + w * (b.g - a.g)), toByte(a.b + w * (b.b - a.b))};
}

Rgb8 idColor(uint64_t id) { return kTab10[mix(id) % 10]; }

Rgb8 particleColor(const ParticleColoring& c, uint64_t id, double speed) {
    switch (c.mode) {
        case ColorBy::Speed: return viridis((speed - c.speedMin) / (c.speedMax - c.speedMin));
        case ColorBy::Id: return idColor(id);
        case ColorBy::Fixed: break;
    }
    return c.fixed;
}

}  // namespace rasp
