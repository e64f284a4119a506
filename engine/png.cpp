// PNG output: stb_image_write's encoder with zlib's deflate at level 1 and a
// fixed SUB row filter (its own deflate and adaptive filters cost 5x the
// time), written by the one output writer (engine/atomic_file.hpp).
#include "engine/png.hpp"

#include "engine/atomic_file.hpp"

#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace {

// stb_image_write's STBIW_ZLIB_COMPRESS hook; stb frees the result with free().
unsigned char* knot_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality) {
    (void)quality; // stb passes its own level 8: speed matters more here
    uLongf size = compressBound(static_cast<uLong>(data_len));
    auto* out = static_cast<unsigned char*>(std::malloc(size));
    if (out == nullptr) return nullptr;
    if (compress2(out, &size, data, static_cast<uLong>(data_len), 1) != Z_OK) {
        std::free(out);
        return nullptr;
    }
    *out_len = static_cast<int>(size);
    return out;
}

} // namespace

#define STBIW_ZLIB_COMPRESS knot_zlib_compress
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace knot {

namespace {

// SUB predicts each byte from its left neighbour: as small as the adaptive
// choice on rendered frames, at a fraction of the time.
constexpr int kPngFilterSub = 1;

void set_filter_once() {
    static const bool done = [] {
        stbi_write_force_png_filter = kPngFilterSub;
        return true;
    }();
    (void)done;
}

} // namespace

std::vector<std::uint8_t> encode_png(const Pixel* xrgb, int w, int h, int stride) {
    if (xrgb == nullptr || w <= 0 || h <= 0 || stride < w)
        throw std::invalid_argument("encode_png: bad image size");
    set_filter_once();
    std::vector<unsigned char> rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    unsigned char* out = rgb.data();
    for (int y = 0; y < h; ++y) {
        const Pixel* row = xrgb + static_cast<std::ptrdiff_t>(y) * stride;
        for (int x = 0; x < w; ++x) {
            const Pixel p = row[x];
            *out++ = static_cast<unsigned char>(p >> 16);
            *out++ = static_cast<unsigned char>(p >> 8);
            *out++ = static_cast<unsigned char>(p);
        }
    }
    int len = 0;
    unsigned char* png = stbi_write_png_to_mem(rgb.data(), w * 3, w, h, 3, &len);
    if (png == nullptr) throw std::runtime_error("encode_png: out of memory");
    std::vector<std::uint8_t> bytes(png, png + len);
    STBIW_FREE(png);
    return bytes;
}

void write_png(const std::string& path, const Pixel* xrgb, int w, int h, int stride) {
    write_file_atomic(path, encode_png(xrgb, w, h, stride));
}

void write_png(const std::string& path, const Framebuffer& fb) {
    write_png(path, fb.color.data(), kScreenW, kScreenH, kScreenW);
}

} // namespace knot
