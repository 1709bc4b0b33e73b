#include "sandbox/gray_frame.h"

#include <png.h>

#include <cstring>

#include "sandbox/errors.h"

namespace rasp {

GrayFrame readPngGray(const std::string& path) {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&image, path.c_str()))
        throw InputError("cannot read PNG '" + path + "': " + image.message);
    image.format = PNG_FORMAT_GRAY;
    GrayFrame f;
    f.width = static_cast<int>(image.width);
    f.height = static_cast<int>(image.height);
    f.pixels.resize(PNG_IMAGE_SIZE(image));
    if (!png_image_finish_read(&image, nullptr, f.pixels.data(), 0, nullptr)) {
        const std::string message = image.message;
        png_image_free(&image);
        throw InputError("cannot decode PNG '" + path + "': " + message);
    }
    return f;
}

}  // namespace rasp
