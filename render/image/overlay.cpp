#include "render/image/overlay.h"

#include <algorithm>
#include <cstdio>

#include "render/image/bitmap_font.h"

namespace rasp {

namespace {

/// Margin between the image edge and overlay items, in font pixels.
constexpr int kMargin = 4;

std::string label(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

double luma(Rgb8 c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace

int overlayScale(int imageHeight) { return std::max(1, imageHeight / 400); }

Rgb8 overlayTextColor(Rgb8 background) { return luma(background) > 127.5 ? Rgb8{0, 0, 0} : Rgb8{255, 255, 255}; }
Rgb8 overlayShadowColor(Rgb8 background) {
    return luma(background) > 127.5 ? Rgb8{255, 255, 255} : Rgb8{0, 0, 0};
}

void drawOverlayLines(Image& image, const std::vector<std::string>& lines, Rgb8 background) {
    const int s = overlayScale(image.height);
    const Rgb8 ink = overlayTextColor(background), shadow = overlayShadowColor(background);
    for (size_t k = 0; k < lines.size(); ++k)
        drawTextShadowed(image, kMargin * s, kMargin * s + static_cast<int>(k) * kLineAdvance * s, lines[k], s, ink,
                         shadow);
}

void drawColorBar(Image& image, const ColorBarSpec& bar, Rgb8 background) {
    const int s = overlayScale(image.height);
    const Rgb8 ink = overlayTextColor(background), shadow = overlayShadowColor(background);
    const int barW = 6 * s, barH = std::max(8, image.height / 2);
    const int x0 = image.width - kMargin * s - barW, y0 = (image.height - barH) / 2;
    // Gradient, top row = max: row r samples the map at the middle of its slice.
    for (int r = 0; r < barH; ++r) {
        const Rgb8 c = viridis(1.0 - (r + 0.5) / barH);
        for (int x = x0; x < x0 + barW; ++x)
            if (image.contains(x, y0 + r)) image.set(x, y0 + r, c);
    }
    // One-pixel frame around the bar.
    for (int x = x0 - 1; x <= x0 + barW; ++x)
        for (int y : {y0 - 1, y0 + barH})
            if (image.contains(x, y)) image.set(x, y, ink);
    for (int y = y0 - 1; y <= y0 + barH; ++y)
        for (int x : {x0 - 1, x0 + barW})
            if (image.contains(x, y)) image.set(x, y, ink);
    // Value labels left of the bar: max at the top edge, middle, min at the bottom edge.
    const int glyphH = kGlyphHeight * s;
    const double mid = 0.5 * (bar.min + bar.max);
    const std::pair<double, int> ticks[] = {{bar.max, y0}, {mid, y0 + barH / 2}, {bar.min, y0 + barH}};
    for (const auto& [value, y] : ticks) {
        const std::string text = label(value);
        drawTextShadowed(image, x0 - 2 * s - textWidth(text, s) - 2 * s, y - glyphH / 2, text, s, ink, shadow);
    }
    // Title above, right-aligned with the bar.
    drawTextShadowed(image, x0 + barW - textWidth(bar.label, s), y0 - 2 * s - kLineAdvance * s, bar.label, s, ink,
                     shadow);
}

std::string formatTimeStamp(double t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.4f ms", t * 1e3);
    return buf;
}

}  // namespace rasp
