// PNG output: RGB, the SUB row filter and knot's own deflate
// (engine/deflate.hpp, about 2.5 times zlib's level 1 and a little smaller),
// into buffers each thread keeps from frame to frame; written by the one
// output writer (engine/atomic_file.hpp). Fresh buffers of 190-270 KB a frame
// cost page faults (glibc maps them, or trims them off the heap again):
// `knot render` spent a third of its time in the kernel. The framing is
// stb_image_write's, and the rows its SUB-filtered rows (the tests compare).
#include "engine/png.hpp"

#include "engine/atomic_file.hpp"
#include "engine/deflate.hpp"
#include "splines/byte_order.hpp"

#include <zlib.h>

#include <array>
#include <limits>
#include <stdexcept>

namespace knot {

namespace {

// SUB predicts each byte from its left neighbour: as small as an adaptive
// choice on rendered frames, at a fraction of the time.
constexpr unsigned char kPngFilterSub = 1;

struct Buffers {
    std::vector<unsigned char> filtered;
};
thread_local Buffers buffers;

// A chunk is its length, type, data, and the CRC-32 of type and data: begun
// with a placeholder length, its data appended, then ended.
std::size_t begin_chunk(std::vector<std::uint8_t>& out, const char (&type)[5]) {
    const std::size_t at = out.size();
    append_be(out, 0);
    out.insert(out.end(), type, type + 4);
    return at;
}

void end_chunk(std::vector<std::uint8_t>& out, std::size_t at) {
    const std::size_t size = out.size() - at - 8;
    store_be(out.data() + at, static_cast<std::uint32_t>(size));
    const uLong crc = crc32(crc32(0, nullptr, 0), out.data() + at + 4, static_cast<uInt>(size + 4));
    append_be(out, static_cast<std::uint32_t>(crc));
}

} // namespace

std::vector<std::uint8_t> encode_png(const Pixel* xrgb, int w, int h, int stride) {
    // The filtered image is one deflate input, under 2^31 bytes.
    constexpr long long kMaxFiltered = std::numeric_limits<int>::max();
    if (xrgb == nullptr || w <= 0 || h <= 0 || stride < w ||
        static_cast<long long>(h) * (1 + 3LL * w) > kMaxFiltered)
        throw std::invalid_argument("encode_png: bad image size");
    Buffers& d = buffers;
    const std::size_t row_bytes = 1 + 3 * static_cast<std::size_t>(w);
    d.filtered.resize(row_bytes * static_cast<std::size_t>(h));
    unsigned char* out = d.filtered.data();
    for (int y = 0; y < h; ++y) {
        const Pixel* row = xrgb + static_cast<std::ptrdiff_t>(y) * stride;
        *out++ = kPngFilterSub;
        Pixel left = 0; // the bytes left of the first pixel count as 0
        for (int x = 0; x < w; ++x) {
            const Pixel p = row[x];
            *out++ = static_cast<unsigned char>((p >> 16) - (left >> 16));
            *out++ = static_cast<unsigned char>((p >> 8) - (left >> 8));
            *out++ = static_cast<unsigned char>(p - left);
            left = p;
        }
    }
    static constexpr std::array<unsigned char, 8> kSignature = {0x89, 'P',  'N',  'G',
                                                                '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> png(kSignature.begin(), kSignature.end());
    std::size_t chunk = begin_chunk(png, "IHDR");
    append_be(png, static_cast<std::uint32_t>(w));
    append_be(png, static_cast<std::uint32_t>(h));
    // 8 bits per channel, colour type RGB; compression, filter method and interlace 0.
    png.insert(png.end(), {8, 2, 0, 0, 0});
    end_chunk(png, chunk);
    chunk = begin_chunk(png, "IDAT");
    deflate_rows(d.filtered.data(), static_cast<std::size_t>(h), row_bytes, 3, png);
    end_chunk(png, chunk);
    end_chunk(png, begin_chunk(png, "IEND"));
    return png;
}

void write_png(const std::string& path, const Pixel* xrgb, int w, int h, int stride) {
    write_file_atomic(path, encode_png(xrgb, w, h, stride));
}

void write_png(const std::string& path, const Framebuffer& fb) {
    write_png(path, fb.color.data(), kScreenW, kScreenH, kScreenW);
}

} // namespace knot
