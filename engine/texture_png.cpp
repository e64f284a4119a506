// A user texture from an image file (PNG, or anything else stb_image reads),
// for the rasterizer: square, a power of two a side, else one clear error.
#include "engine/texture.hpp"

#include <stdexcept>
#include <string>

// Internal linkage, so the tests' own copy of stb_image cannot clash.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#include <stb_image.h>

#include <fstream>
#include <iterator>
#include <vector>

namespace knot {

Texture load_texture_png(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open the texture file");
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    constexpr std::size_t kMaxFile = std::size_t{64} << 20;
    if (bytes.empty() || bytes.size() > kMaxFile)
        throw std::runtime_error(path + ": not a PNG texture (empty or over 64 MiB)");
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &channels, 3);
    if (data == nullptr) throw std::runtime_error(path + ": not a readable PNG (" + stbi_failure_reason() + ")");
    int log2 = 0;
    while (log2 <= kMaxTextureLog2 && (1 << log2) < w) ++log2;
    if (w != h || (1 << log2) != w || log2 > kMaxTextureLog2) {
        stbi_image_free(data);
        throw std::runtime_error(path + ": a texture must be square with a power-of-two side of 1 to 1024 texels, not " +
                                 std::to_string(w) + "x" + std::to_string(h));
    }
    Texture t = make_texture(log2);
    for (std::size_t i = 0; i < t.texels.size(); ++i)
        t.texels[i] = (Pixel{data[3 * i]} << 16) | (Pixel{data[3 * i + 1]} << 8) | data[3 * i + 2];
    stbi_image_free(data);
    return t;
}

} // namespace knot
