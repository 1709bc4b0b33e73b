#pragma once
// A 5 × 7 pixel bitmap font (our own glyphs) for the time stamp and the colour bar labels, drawn into the
// image after it has been read back from OpenGL: no font files, no FreeType, the same pixels everywhere.
// Covers ASCII letters, digits, space and . , : ; - + = / ( ) [ ] % _ * # ' < > ^ | ! ? "; any other
// character is drawn as a hollow box.
#include <string_view>

#include "render/image/image.h"

namespace rasp {

/// Glyph cell: 5 × 7 pixels of the glyph plus 1 column and 2 rows of spacing, times the scale.
constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
constexpr int kGlyphAdvance = 6, kLineAdvance = 9;

/// Width [px] of `text` drawn at integer `scale` ≥ 1 (no trailing spacing column).
int textWidth(std::string_view text, int scale);

/// Draws `text` with its top-left corner at (x, y) [px], each font pixel a scale × scale block; pixels
/// outside the image are skipped. '\n' is not special (one line per call).
void drawText(Image& image, int x, int y, std::string_view text, int scale, Rgb8 color);

/// drawText with a one-font-pixel drop shadow down and to the right, legible on any background.
void drawTextShadowed(Image& image, int x, int y, std::string_view text, int scale, Rgb8 color, Rgb8 shadow);

}  // namespace rasp
