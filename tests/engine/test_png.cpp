// PNG output: exact round trip through a decoder, written whole.
#include "engine/png.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wall"
#pragma GCC diagnostic ignored "-Wextra"
#endif
#include <stb/stb_image.h>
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
