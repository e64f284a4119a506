// libFuzzer entry point: arbitrary bytes as a user texture PNG (knot's chunk
// walk, CRC and palette checks, then stb_image). A refusal must be a
// std::runtime_error with a reason; a texture must be square with a
// power-of-two side and hold exactly its texels, and decoding the same bytes
// twice must give the same texels (a palette's unset entries once changed
// from run to run).
#include "engine/texture.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        const knot::Texture t = knot::decode_texture_png(bytes, "fuzz.png");
        const auto side = static_cast<std::size_t>(t.size());
        if (side == 0 || (side & (side - 1)) != 0 || t.texels.size() != side * side) std::abort();
        if (knot::decode_texture_png(bytes, "fuzz.png").texels != t.texels) std::abort();
    } catch (const std::runtime_error& e) {
        if (std::string(e.what()).empty()) std::abort();
    }
    return 0;
}
