#pragma once
// An 8-bit RGB image as the renderer returns it, and its PNG file.
#include <cstdint>
#include <string>
#include <vector>

#include "render/image/color_map.h"

namespace rasp {

/// 8-bit RGB, rows top to bottom (row 0 is the top of the picture), 3 bytes per pixel, no padding.
struct Image {
    int width = 0, height = 0;  ///< [px]
    std::vector<uint8_t> rgb;   ///< width · height · 3 bytes

    Image() = default;
    Image(int w, int h, Rgb8 fill = {});
    Rgb8 at(int column, int row) const {
        const uint8_t* p = &rgb[3 * (static_cast<size_t>(row) * width + column)];
        return {p[0], p[1], p[2]};
    }
    void set(int column, int row, Rgb8 c) {
        uint8_t* p = &rgb[3 * (static_cast<size_t>(row) * width + column)];
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
    }
    bool contains(int column, int row) const { return column >= 0 && row >= 0 && column < width && row < height; }
};

/// The PNG file's bytes: 8-bit RGB, zlib level 1 with the "up" filter (fast; docs/performance.md);
/// chunks IHDR, sRGB (the values are display-encoded), IDAT, IEND and nothing else (no tIME or text),
/// so the same image always gives the same bytes. Throws std::runtime_error if libpng fails.
std::string encodePng(const Image& image);

/// Writes encodePng(image) to `path` atomically (a temporary file in the same directory, then rename;
/// sandbox/core/atomic_file.h). Throws std::runtime_error naming the path on failure.
void writePng(const Image& image, const std::string& path);

/// Per-channel mean of equally sized images, rounded to nearest (ties up): the motion-blurred frame of
/// sub-frames taken across the exposure. Throws std::invalid_argument for an empty list or mixed sizes.
Image averageImages(const std::vector<Image>& images);

}  // namespace rasp
