#include "png_files.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>

namespace shadetree::io {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// libpng reports an error by calling this, which must not return: it keeps
// the message and jumps back to encode's setjmp.
void pngError(png_structp png, png_const_charp message) {
    *static_cast<std::string*>(png_get_error_ptr(png)) = message;
    png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

// libpng's part, apart: after setjmp nothing here has a destructor the jump would skip.
bool encode(std::FILE* file, int width, int height, int bits, int colourType, png_bytep* rows, std::string* error) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, pngError, pngWarning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        *error = "out of memory";
        return false;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, file);
    png_set_compression_level(png, kDeflateLevel);
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), bits, colourType, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_write_image(png, rows);
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

bool writePng(const std::string& path, const ImageToWrite& image, std::string& error) {
    const size_t nc = image.channels.size();
    if (nc < 1 || nc > 4) {
        error = "PNG holds one to four channels, not " + std::to_string(nc);
        return false;
    }
    if (image.type != SampleType::UInt8 && image.type != SampleType::UInt16) {
        error = "PNG holds only 8- and 16-bit samples";
        return false;
    }
    const int bits = image.type == SampleType::UInt8 ? 8 : 16;
    const long top = bits == 8 ? 255 : 65535;
    const int colour[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    std::vector<png_byte> bytes(image.pixels.size() * size_t(bits / 8));
    // PNG's colour is not premultiplied by alpha (the PNG specification, 12.8)
    // as a render's is: colour is divided by alpha, as OpenImageIO writes PNG.
    const bool hasAlpha = nc == 2 || nc == 4;
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        float sample = image.pixels[i];
        const float alpha = image.pixels[i - i % nc + nc - 1];
        if (hasAlpha && i % nc != nc - 1 && alpha > 0) sample *= float(top) / alpha;
        const long v = std::clamp(std::lround(sample), 0l, top);
        if (bits == 8) bytes[i] = png_byte(v);
        else bytes[2 * i] = png_byte(v >> 8), bytes[2 * i + 1] = png_byte(v & 0xff);  // PNG is big-endian
    }
    std::vector<png_bytep> rows(size_t(image.height));
    for (int y = 0; y < image.height; ++y) rows[size_t(y)] = bytes.data() + size_t(y) * image.width * nc * size_t(bits / 8);

    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
    if (!file) {
        error = "cannot create the file";
        return false;
    }
    if (!encode(file.get(), image.width, image.height, bits, colour[nc - 1], rows.data(), &error)) return false;
    if (std::fflush(file.get()) != 0) {
        error = "cannot write the file";
        return false;
    }
    return true;
}

}  // namespace shadetree::io
