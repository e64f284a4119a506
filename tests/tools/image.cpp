// PNG helpers for the tools tests.
#include "tests/tools/image.hpp"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb_image.h>

#include <set>
#include <stdexcept>

namespace knot::test {

Size png_size(const std::string& b) {
    static const char kSig[] = "\x89PNG\r\n\x1a\n";
    if (b.size() < 24 || b.compare(0, 8, kSig, 8) != 0 || b.compare(12, 4, "IHDR") != 0) return {};
    auto be32 = [&](std::size_t i) {
        return static_cast<int>(
            (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i])) << 24) |
            (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i + 1])) << 16) |
            (static_cast<std::uint32_t>(static_cast<unsigned char>(b[i + 2])) << 8) |
            static_cast<std::uint32_t>(static_cast<unsigned char>(b[i + 3])));
    };
    return {be32(16), be32(20)};
}

Image load_png(const std::string& path) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 3);
    if (!data) throw std::runtime_error("cannot decode " + path);
    Image img;
    img.w = w;
    img.h = h;
    img.px.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (std::size_t i = 0; i < img.px.size(); ++i)
        img.px[i] = (std::uint32_t{data[3 * i]} << 16) | (std::uint32_t{data[3 * i + 1]} << 8) |
                    data[3 * i + 2];
    stbi_image_free(data);
    return img;
}

std::size_t distinct_colours(const Image& img) {
    return std::set<std::uint32_t>(img.px.begin(), img.px.end()).size();
}

} // namespace knot::test
