// A user texture from the bytes of a PNG file, for the rasterizer: square,
// a power of two a side, else one clear error. (Reading the file is the
// tools' business: tools/input_file.hpp.)
#include "engine/texture.hpp"
#include "splines/byte_order.hpp"
#include "splines/shown_path.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

// stb_image allocates what a file asks for: its inflater grows its output as
// long as the compressed data goes on (a 4 MiB file of zeros asks for 4 GiB).
// The largest texture, 1024 x 1024 16-bit RGBA, needs 8 MiB a buffer; a larger
// request is refused (stb_image then fails with "outofmem").
static constexpr std::size_t kMaxStbAllocation = std::size_t{32} << 20;
static void* capped_malloc(std::size_t n) {
    return n > kMaxStbAllocation ? nullptr : std::malloc(n);
}
static void* capped_realloc(void* p, std::size_t n) {
    return n > kMaxStbAllocation ? nullptr : std::realloc(p, n);
}
#define STBI_MALLOC(n) capped_malloc(n)
#define STBI_REALLOC(p, n) capped_realloc(p, n)
#define STBI_FREE(p) std::free(p)

// Internal linkage, so the tests' own copy of stb_image cannot clash.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_NO_STDIO
#include <stb_image.h>

namespace knot {

Texture decode_texture_png(std::string_view bytes, const std::string& name) {
    if (bytes.empty()) throw std::runtime_error(shown_path(name) + ": the texture file is empty");
    if (bytes.size() > kMaxTexturePngBytes)
        throw std::runtime_error(shown_path(name) + ": the texture file is larger than 64 MiB");
    // stb_image keeps a file's failure reason (this thread's, in this file's
    // copy of it) until the next failure: cleared, an earlier texture's
    // reason is never reported for this one.
    stbi__g_failure_reason = nullptr;
    const auto* png = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = static_cast<int>(bytes.size());
    const bool signed_png = bytes.starts_with("\x89PNG\r\n\x1a\n");
    auto unreadable = [&] {
        // A PNG that stops before its IEND chunk is cut short, whatever stb
        // calls it ("unknown image type" for one cut inside its header).
        if (signed_png && bytes.find("IEND") == std::string_view::npos)
            return std::runtime_error(shown_path(name) +
                                      ": not a readable PNG (cut short: no IEND chunk)");
        // stb_image leaves no reason for some refusals (a chunk length past
        // the file's end): null, never a string.
        const char* reason = stbi_failure_reason();
        const std::string why = reason != nullptr ? reason : "corrupt data";
        return std::runtime_error(
            shown_path(name) + ": not a readable PNG (" +
            (why == "outofmem" ? "more image data than its size holds" : why) + ")");
    };
    const auto wrong_size = [&](std::uint32_t width, std::uint32_t height) {
        return std::runtime_error(
            shown_path(name) +
            ": a texture must be square with a power-of-two side of 1 to 1024 texels, not " +
            std::to_string(width) + "x" + std::to_string(height));
    };
    const auto texture_side = [](std::uint32_t side) {
        return side >= 1 && side <= (1u << kMaxTextureLog2) && (side & (side - 1)) == 0;
    };
    // The size from the header, before any pixel is decoded: a 16384 x 16384
    // image is refused without the gigabyte its pixels would take. IHDR's own
    // numbers first (stb_image calls 2^30 x 2^30 "too large" or worse).
    if (signed_png && bytes.size() >= 24 && bytes.substr(12, 4) == "IHDR") {
        const std::uint32_t iw = read_be(bytes, 16), ih = read_be(bytes, 20);
        if (iw != ih || !texture_side(iw)) throw wrong_size(iw, ih);
    }
    int w = 0, h = 0, channels = 0;
    if (stbi_info_from_memory(png, size, &w, &h, &channels) == 0) throw unreadable();
    if (w != h || !texture_side(static_cast<std::uint32_t>(w)))
        throw wrong_size(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
    int log2 = 0;
    while ((1 << log2) < w)
        ++log2;
    stbi_uc* data = stbi_load_from_memory(png, size, &w, &h, &channels, 3);
    if (data == nullptr) throw unreadable();
    Texture t = make_texture(log2);
    for (std::size_t i = 0; i < t.texels.size(); ++i)
        t.texels[i] = (Pixel{data[3 * i]} << 16) | (Pixel{data[3 * i + 1]} << 8) | data[3 * i + 2];
    stbi_image_free(data);
    return t;
}

} // namespace knot
