// PNG output: exact round trip through a decoder, written whole.
#include "engine/png.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#include <zlib.h>

#include <algorithm>
#include <cstdlib>

// The reference encoder: stb_image_write with the SUB filter forced (its
// deflate through zlib's, by its compression hook).
namespace {
unsigned char* reference_zlib(unsigned char* data, int data_len, int* out_len, int) {
    uLongf size = compressBound(static_cast<uLong>(data_len));
    auto* out = static_cast<unsigned char*>(std::malloc(size));
    if (out != nullptr && compress2(out, &size, data, static_cast<uLong>(data_len), 1) != Z_OK) {
        std::free(out);
        return nullptr;
    }
    *out_len = static_cast<int>(size);
    return out;
}
} // namespace
#define STBIW_ZLIB_COMPRESS reference_zlib
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>

using namespace knot;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
    return knot::test::fresh_dir("engine_png/" + name);
}

std::vector<std::uint8_t> read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int entries(const fs::path& d) {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(d))
        ++n;
    return n;
}
} // namespace

TEST_CASE("a frame encodes to a PNG that decodes back exactly") {
    auto fb = std::make_unique<Framebuffer>();
    for (int i = 0; i < kScreenPixels; ++i)
        fb->color[static_cast<std::size_t>(i)] = rgb(i % 251, (i / 320) * 5 % 256, (i * 7) % 253);
    const std::vector<std::uint8_t> png =
        encode_png(fb->color.data(), kScreenW, kScreenH, kScreenW);
    CHECK(png[1] == 'P');
    int w = 0, h = 0, n = 0;
    unsigned char* px =
        stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 3);
    REQUIRE(px != nullptr);
    CHECK(w == 320);
    CHECK(h == 200);
    CHECK(n == 3);
    int bad = 0;
    for (int i = 0; i < kScreenPixels; ++i) {
        const unsigned char* p = px + 3 * i;
        bad += rgb(p[0], p[1], p[2]) != fb->color[static_cast<std::size_t>(i)];
    }
    stbi_image_free(px);
    CHECK(bad == 0);
}

namespace {
std::vector<std::uint8_t> reference_png(const Pixel* xrgb, int w, int h, int stride) {
    std::vector<unsigned char> rgb;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Pixel p = xrgb[static_cast<std::ptrdiff_t>(y) * stride + x];
            rgb.insert(rgb.end(),
                       {static_cast<unsigned char>(p >> 16), static_cast<unsigned char>(p >> 8),
                        static_cast<unsigned char>(p)});
        }
    stbi_write_force_png_filter = 1; // SUB
    int len = 0;
    unsigned char* png = stbi_write_png_to_mem(rgb.data(), w * 3, w, h, 3, &len);
    REQUIRE(png != nullptr);
    std::vector<std::uint8_t> bytes(png, png + len);
    std::free(png);
    return bytes;
}
} // namespace

namespace {
// The payload of the first chunk of `type`, and whether its CRC is right.
struct Chunk {
    std::vector<std::uint8_t> data;
    bool crc_ok = false;
};
Chunk find_chunk(const std::vector<std::uint8_t>& png, const char* type) {
    auto u32 = [&](std::size_t at) {
        return std::uint32_t{png[at]} << 24 | std::uint32_t{png[at + 1]} << 16 |
               std::uint32_t{png[at + 2]} << 8 | std::uint32_t{png[at + 3]};
    };
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::size_t len = u32(at);
        REQUIRE(at + 12 + len <= png.size());
        if (std::equal(type, type + 4, png.begin() + static_cast<std::ptrdiff_t>(at + 4))) {
            const uLong crc = crc32(0, png.data() + at + 4, static_cast<uInt>(len + 4));
            return {{png.begin() + static_cast<std::ptrdiff_t>(at + 8),
                     png.begin() + static_cast<std::ptrdiff_t>(at + 8 + len)},
                    crc == u32(at + 8 + len)};
        }
        at += 12 + len;
    }
    FAIL("no chunk " << type);
    return {};
}

std::vector<std::uint8_t> inflate_all(const std::vector<std::uint8_t>& z, std::size_t size) {
    std::vector<std::uint8_t> out(size + 1);
    uLongf n = static_cast<uLongf>(out.size());
    REQUIRE(uncompress(out.data(), &n, z.data(), static_cast<uLong>(z.size())) == Z_OK);
    out.resize(n);
    return out;
}
} // namespace

TEST_CASE("encode_png frames its image as stb_image_write does, and its rows inflate to stb's "
          "SUB-filtered rows") {
    // Images of several sizes and kinds, each encoded twice in a row (the
    // encoder keeps its buffers between calls), with the unused top byte of
    // the pixels set in some: it must not reach the file. The signature,
    // IHDR and IEND are byte for byte stb's; the IDAT is knot's own deflate
    // (engine/deflate.hpp), so it is checked by zlib's inflate instead.
    std::uint32_t seed = 12345;
    auto next = [&seed] { return seed = seed * 1664525u + 1013904223u; };
    struct Case {
        int w, h, stride;
        int kind; // 0 noise, 1 gradients, 2 flat with a few dots
    };
    for (const Case c :
         {Case{1, 1, 1, 0}, Case{3, 2, 10, 0}, Case{320, 200, 320, 1}, Case{320, 200, 320, 0},
          Case{17, 5, 19, 2}, Case{640, 212, 640, 1}, Case{1, 300, 4, 0}, Case{320, 200, 320, 2}}) {
        CAPTURE(c.w);
        CAPTURE(c.h);
        CAPTURE(c.kind);
        std::vector<Pixel> img(static_cast<std::size_t>(c.stride) * static_cast<std::size_t>(c.h));
        for (std::size_t i = 0; i < img.size(); ++i) {
            const auto x = static_cast<int>(i % static_cast<std::size_t>(c.stride));
            const auto y = static_cast<int>(i / static_cast<std::size_t>(c.stride));
            Pixel p = 0;
            if (c.kind == 0) p = next();
            if (c.kind == 1)
                p = rgb(x % 256, y % 256, (x * y) % 256) | (i % 3 == 0 ? 0xFF000000u : 0);
            if (c.kind == 2) p = (next() % 97 == 0) ? rgb(255, 0, 128) : rgb(16, 16, 40);
            img[i] = p;
        }
        const auto expected = reference_png(img.data(), c.w, c.h, c.stride);
        const auto png = encode_png(img.data(), c.w, c.h, c.stride);
        CHECK(encode_png(img.data(), c.w, c.h, c.stride) == png);
        constexpr std::size_t kHead = 8 + 25; // signature and IHDR
        REQUIRE(png.size() > kHead + 12);
        CHECK(std::equal(png.begin(), png.begin() + kHead, expected.begin()));
        CHECK(std::equal(png.end() - 12, png.end(), expected.end() - 12)); // IEND
        const Chunk ours = find_chunk(png, "IDAT"), theirs = find_chunk(expected, "IDAT");
        CHECK(ours.crc_ok);
        REQUIRE(theirs.crc_ok);
        const std::size_t rows =
            static_cast<std::size_t>(c.h) * (1 + 3 * static_cast<std::size_t>(c.w));
        CHECK(inflate_all(ours.data, rows) == inflate_all(theirs.data, rows));
    }
}

TEST_CASE("a sub-rectangle with a stride encodes only that rectangle") {
    std::vector<Pixel> img(10 * 4, rgb(1, 2, 3));
    img[1 * 10 + 2] = rgb(200, 100, 50);
    const auto png = encode_png(img.data() + 10 + 2, 3, 2, 10);
    int w = 0, h = 0, n = 0;
    unsigned char* px =
        stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 3);
    REQUIRE(px != nullptr);
    CHECK(w == 3);
    CHECK(h == 2);
    CHECK(rgb(px[0], px[1], px[2]) == rgb(200, 100, 50));
    CHECK(rgb(px[3], px[4], px[5]) == rgb(1, 2, 3));
    stbi_image_free(px);
    CHECK_THROWS_AS(encode_png(img.data(), 0, 2, 10), std::invalid_argument);
    CHECK_THROWS_AS(encode_png(img.data(), 3, 2, 2), std::invalid_argument);
    CHECK_THROWS_AS(encode_png(nullptr, 3, 2, 10), std::invalid_argument);
    // Over 2^31 bytes of filtered rows: refused before anything is read.
    CHECK_THROWS_AS(encode_png(img.data(), 1 << 16, 1 << 15, 1 << 16), std::invalid_argument);
}

TEST_CASE("write_png writes the whole file under its name and leaves no temporary") {
    const fs::path d = fresh_dir("ok");
    const fs::path p = d / "frame.png";
    auto fb = std::make_unique<Framebuffer>();
    fb->color.fill(rgb(9, 9, 9));
    write_png(p.string(), *fb);
    CHECK(entries(d) == 1);
    CHECK(read_all(p) == encode_png(fb->color.data(), kScreenW, kScreenH, kScreenW));
    // Overwriting replaces the file whole.
    fb->color.fill(rgb(200, 0, 0));
    write_png(p.string(), *fb);
    CHECK(entries(d) == 1);
    CHECK(read_all(p) == encode_png(fb->color.data(), kScreenW, kScreenH, kScreenW));
}
