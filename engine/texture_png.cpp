// A user texture from the bytes of a PNG file, for the rasterizer: square,
// a power of two a side, else one clear error. (Reading the file is the
// tools' business: tools/input_file.hpp.)
#include "engine/texture.hpp"

#include <stdexcept>
#include <string>

// Internal linkage, so the tests' own copy of stb_image cannot clash.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#include <stb_image.h>

namespace knot {

Texture decode_texture_png(std::string_view bytes, const std::string& name) {
    if (bytes.empty()) throw std::runtime_error(name + ": the texture file is empty");
    if (bytes.size() > kMaxTexturePngBytes)
        throw std::runtime_error(name + ": the texture file is larger than 64 MiB");
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                          static_cast<int>(bytes.size()), &w, &h, &channels, 3);
    if (data == nullptr)
        throw std::runtime_error(name + ": not a readable PNG (" + stbi_failure_reason() + ")");
    int log2 = 0;
    while (log2 <= kMaxTextureLog2 && (1 << log2) < w)
        ++log2;
    if (w != h || (1 << log2) != w || log2 > kMaxTextureLog2) {
        stbi_image_free(data);
        throw std::runtime_error(
            name + ": a texture must be square with a power-of-two side of 1 to 1024 texels, not " +
            std::to_string(w) + "x" + std::to_string(h));
    }
    Texture t = make_texture(log2);
    for (std::size_t i = 0; i < t.texels.size(); ++i)
        t.texels[i] = (Pixel{data[3 * i]} << 16) | (Pixel{data[3 * i + 1]} << 8) | data[3 * i + 2];
    stbi_image_free(data);
    return t;
}

} // namespace knot
