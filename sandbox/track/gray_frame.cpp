#include "sandbox/track/gray_frame.h"

#include <png.h>

#include <cstring>

#include "sandbox/core/errors.h"

namespace rasp {

GrayFrame readPngGray(const std::string& path) {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str()))
        throw InputError("cannot read PNG '" + path + "': " + image.message);
    // RGB, not libpng's GRAY: its colour-to-grey conversion goes through linear light and stores linear
    // 8-bit values, which quantises a dark background (sRGB 30 → linear 3) and its noise away.
    image.format = PNG_FORMAT_RGB;
    std::vector<uint8_t> rgb(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) {
        const std::string message = image.message;
        png_image_free(&image);
        throw InputError("cannot decode PNG '" + path + "': " + message);
    }
    GrayFrame f;
    f.width = static_cast<int>(image.width);
    f.height = static_cast<int>(image.height);
    f.pixels.resize(size_t(f.width) * f.height);
    for (size_t q = 0; q < f.pixels.size(); ++q)
        f.pixels[q] = uint8_t((int(rgb[3 * q]) + rgb[3 * q + 1] + rgb[3 * q + 2] + 1) / 3);
    return f;
}

}  // namespace rasp
