#include "render/image/image.h"

#include <png.h>

#include <stdexcept>
#include <string>

#include "sandbox/core/atomic_file.h"

namespace rasp {

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3) {
    for (size_t k = 0; k < rgb.size(); k += 3) {
        rgb[k] = fill.r;
        rgb[k + 1] = fill.g;
        rgb[k + 2] = fill.b;
    }
}

namespace {

/// libpng's callbacks; errors longjmp back to encodePng (libpng's own mechanism, png_jmpbuf).
struct PngSink {
    std::string bytes;
    std::string error;
};

void pngWrite(png_structp png, png_bytep data, png_size_t length) {
    auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
    try {
        sink->bytes.append(reinterpret_cast<const char*>(data), length);
    } catch (const std::exception& e) {
        png_error(png, e.what());  // does not return
    }
}

void pngFlush(png_structp) {}

[[noreturn]] void pngError(png_structp png, png_const_charp message) {
    static_cast<PngSink*>(png_get_error_ptr(png))->error = message;
    png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

/// Writes the rows; returns false if libpng reported an error. No C++ object is created between setjmp
/// and the end of this function, so the longjmp skips no destructor.
bool writeRows(png_structp png, png_infop info, const Image& image) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
    png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    // Speed over size: zlib level 1 with the "up" filter encodes a frame several times faster than
    // libpng's defaults (level 6, adaptive filters) for files only slightly larger (docs/performance.md,
    // "Design decisions").
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
    png_write_info(png, info);
    const size_t stride = static_cast<size_t>(image.width) * 3;
    for (int row = 0; row < image.height; ++row)
        png_write_row(png, const_cast<png_bytep>(image.rgb.data() + row * stride));
    png_write_end(png, nullptr);
    return true;
}

}  // namespace

std::string encodePng(const Image& image) {
    if (image.width < 1 || image.height < 1 || image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3)
        throw std::runtime_error("encodePng: image of " + std::to_string(image.width) + " x " +
                                 std::to_string(image.height) + " px with " + std::to_string(image.rgb.size()) +
                                 " bytes is not a valid RGB image");
    PngSink sink;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("libpng: cannot create a write structure");
    }
    png_set_write_fn(png, &sink, pngWrite, pngFlush);
    const bool ok = writeRows(png, info, image);
    png_destroy_write_struct(&png, &info);
    if (!ok) throw std::runtime_error("libpng: " + sink.error);
    return std::move(sink.bytes);
}

void writePng(const Image& image, const std::string& path) { writeFileAtomic(path, encodePng(image)); }

Image averageImages(const std::vector<Image>& images) {
    if (images.empty()) throw std::invalid_argument("averageImages: no images");
    const Image& first = images.front();
    for (const Image& im : images)
        if (im.width != first.width || im.height != first.height || im.rgb.size() != first.rgb.size())
            throw std::invalid_argument("averageImages: images of different sizes");
    if (images.size() == 1) return first;
    Image out;
    out.width = first.width;
    out.height = first.height;
    out.rgb.resize(first.rgb.size());
    const uint32_t n = static_cast<uint32_t>(images.size());
    std::vector<uint32_t> sum(first.rgb.size(), 0);
    for (const Image& im : images)
        for (size_t k = 0; k < sum.size(); ++k) sum[k] += im.rgb[k];
    for (size_t k = 0; k < sum.size(); ++k) out.rgb[k] = static_cast<uint8_t>((2 * sum[k] + n) / (2 * n));
    return out;
}

}  // namespace rasp
