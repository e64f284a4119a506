// A user texture from the bytes of a PNG file, for the rasterizer: square,
// a power of two a side, else one clear error. (Reading the file is the
// tools' business: tools/input_file.hpp.)
#include "engine/texture.hpp"
#include "splines/byte_order.hpp"
#include "splines/shown_path.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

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

namespace {

// What the chunk walk finds: the first chunk whose CRC is wrong, and the
// palette (PLTE) as stored.
struct PngChunks {
    std::string bad_crc; // the chunk's type, "" when every CRC holds
    std::size_t plte_at = 0, plte_length = 0;
    std::size_t trns_length = 0; // the first tRNS's, 0 without one
};

// Walks the chunks after the signature up to IEND, or to one that runs past
// the file (stb_image's to refuse). stb_image reads no CRC: a damaged file
// would decode to whatever its bytes now say.
PngChunks walk_chunks(std::string_view b) {
    PngChunks out;
    for (std::size_t at = 8; at + 12 <= b.size();) {
        const std::size_t length = read_be(b, at);
        if (length > b.size() - at - 12) break;
        const std::string_view type = b.substr(at + 4, 4);
        const auto* body = reinterpret_cast<const Bytef*>(b.data() + at + 4);
        if (crc32(crc32(0, nullptr, 0), body, static_cast<uInt>(length + 4)) !=
            read_be(b, at + 8 + length)) {
            out.bad_crc = std::string(type);
            return out;
        }
        if (type == "PLTE") {
            out.plte_at = at;
            out.plte_length = length;
        }
        if (type == "tRNS" && out.trns_length == 0) out.trns_length = length;
        if (type == "IEND") break;
        at += 12 + length;
    }
    return out;
}

} // namespace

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
    const PngChunks chunks = signed_png ? walk_chunks(bytes) : PngChunks{};
    if (!chunks.bad_crc.empty())
        throw std::runtime_error(shown_path(name) + ": not a readable PNG (its " +
                                 shown_path(chunks.bad_crc) +
                                 " chunk fails its CRC check: a damaged file)");
    int w = 0, h = 0, channels = 0;
    if (stbi_info_from_memory(png, size, &w, &h, &channels) == 0) throw unreadable();
    if (w != h || !texture_side(static_cast<std::uint32_t>(w)))
        throw wrong_size(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(h));
    int log2 = 0;
    while ((1 << log2) < w)
        ++log2;
    const auto decode = [&](const stbi_uc* file, int file_size) {
        std::vector<Pixel> texels;
        stbi_uc* data = stbi_load_from_memory(file, file_size, &w, &h, &channels, 3);
        if (data == nullptr) throw unreadable();
        texels.resize(std::size_t{1} << (2 * log2));
        for (std::size_t i = 0; i < texels.size(); ++i)
            texels[i] =
                (Pixel{data[3 * i]} << 16) | (Pixel{data[3 * i + 1]} << 8) | data[3 * i + 2];
        stbi_image_free(data);
        return texels;
    };
    Texture t = make_texture(log2);
    // A palette image (colour type 3) whose PLTE holds fewer entries than its
    // bit depth can index: stb_image leaves the rest of its palette
    // uninitialised, so a pixel indexing past the PLTE would take stack
    // garbage. Decoded twice with the missing entries black, then white:
    // the same texels mean no pixel uses them, else the file is refused.
    const unsigned depth = bytes.size() >= 26 ? static_cast<unsigned char>(bytes[24]) : 0;
    const bool palette = signed_png && bytes.size() >= 26 && bytes[25] == 3 && depth <= 8;
    const std::size_t indexable = std::size_t{1} << depth;
    // (A PLTE of no whole number of entries, or none, is stb_image's to refuse.)
    const std::size_t entries = chunks.plte_length / 3;
    if (!palette || chunks.plte_at == 0 || chunks.plte_length % 3 != 0 || entries >= indexable) {
        t.texels = decode(png, size);
        return t;
    }
    // stb_image checks a tRNS against the PLTE's entries: against the grown
    // PLTE a tRNS too long for the file's own would pass.
    if (chunks.trns_length > entries)
        throw std::runtime_error(shown_path(name) + ": not a readable PNG (bad tRNS len)");
    // The PLTE grown to every entry the depth indexes (its CRC is not read
    // again: stb_image reads none).
    const std::size_t old_length = chunks.plte_length, new_length = 3 * indexable;
    std::string grown(bytes.substr(0, chunks.plte_at));
    grown.push_back(static_cast<char>(new_length >> 24));
    grown.push_back(static_cast<char>(new_length >> 16));
    grown.push_back(static_cast<char>(new_length >> 8));
    grown.push_back(static_cast<char>(new_length));
    grown += bytes.substr(chunks.plte_at + 4, 4 + old_length);
    const std::size_t fill_at = grown.size();
    grown.append(new_length - old_length, '\0');
    grown += bytes.substr(chunks.plte_at + 8 + old_length);
    if (grown.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw unreadable();
    const auto decode_grown = [&] {
        return decode(reinterpret_cast<const stbi_uc*>(grown.data()),
                      static_cast<int>(grown.size()));
    };
    t.texels = decode_grown();
    std::fill(grown.begin() + static_cast<std::ptrdiff_t>(fill_at),
              grown.begin() + static_cast<std::ptrdiff_t>(fill_at + new_length - old_length),
              '\xff');
    if (decode_grown() != t.texels)
        throw std::runtime_error(shown_path(name) +
                                 ": not a readable PNG (a pixel indexes past its " +
                                 std::to_string(entries) + "-entry palette)");
    return t;
}

} // namespace knot
