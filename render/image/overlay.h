#pragma once
// What is drawn over the rendered scene after read-back: text lines (the time stamp) in the top left
// corner and the speed colour bar on the right edge, in the bitmap font of render/image/bitmap_font.h.
// Sizes scale with the image height (font pixel = max(1, height/400) image pixels), so a 1280 × 800
// frame gets 10 × 14 px glyphs.
#include <string>
#include <vector>

#include "render/image/image.h"

namespace rasp {

/// A vertical colour bar of the viridis map (render/image/color_map.h): `max` at the top, `min` at the
/// bottom, with three value labels and a title above.
struct ColorBarSpec {
    double min = 0, max = 1;               ///< values at the ends of the bar (e.g. speed [m/s])
    std::string label = "speed [m/s]";     ///< title above the bar
};

/// Integer size of one font pixel for an image of this height.
int overlayScale(int imageHeight);

/// Text colour that reads on `background` (white or black, by Rec. 709 luma), and its shadow colour.
Rgb8 overlayTextColor(Rgb8 background);
Rgb8 overlayShadowColor(Rgb8 background);

/// Draws `lines` top to bottom from the top-left corner, 4 font pixels from the edges.
void drawOverlayLines(Image& image, const std::vector<std::string>& lines, Rgb8 background);

/// Draws the colour bar at the right edge, vertically centred, half the image height tall.
void drawColorBar(Image& image, const ColorBarSpec& bar, Rgb8 background);

/// "t = 12.3400 ms": simulated time t [s] in milliseconds with 0.1 µs resolution (a 10 000 fps
/// camera's frame interval is 100 µs).
std::string formatTimeStamp(double t);

}  // namespace rasp
