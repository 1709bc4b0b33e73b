#pragma once
// One 8-bit grey video frame, the tracker's input (sandbox/track/track_detect.h), and its PNG reader.
#include <cstdint>
#include <string>
#include <vector>

namespace rasp {

/// 8-bit grey image, rows top to bottom (row 0 at the top), no padding. Pixel (column i, row j) is
/// centred at (u, v) = (i, j) (OpenCV's convention, render/camera/camera.h).
struct GrayFrame {
    int width = 0, height = 0;      ///< [px]
    std::vector<uint8_t> pixels;    ///< width · height values
    uint8_t at(int i, int j) const { return pixels[static_cast<size_t>(j) * width + i]; }
};

/// Reads a PNG (any colour type and bit depth) as 8-bit grey, the mean of its 8-bit sRGB channels
/// (rounded): equal weights rather than luminance weights, so that a particle of any colour counts by
/// its brightness in all channels (a grey image gives its own values). Throws InputError naming the
/// path if the file cannot be read or decoded.
GrayFrame readPngGray(const std::string& path);

}  // namespace rasp
