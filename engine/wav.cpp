// WAV output (see wav.hpp): the 44-byte canonical header, then little-endian samples.
#include "engine/wav.hpp"

namespace knot {

std::vector<std::uint8_t> encode_wav(const std::vector<std::int16_t>& pcm, int rate) {
    const std::uint32_t bytes = static_cast<std::uint32_t>(pcm.size() * 2);
    std::vector<std::uint8_t> out(44 + std::size_t{bytes});
    std::size_t at = 0;
    const auto put = [&out, &at](std::uint32_t v, int n) {
        for (int i = 0; i < n; ++i)
            out[at++] = static_cast<std::uint8_t>(v >> (8 * i));
    };
    const auto tag = [&out, &at](const char* t) {
        for (int i = 0; i < 4; ++i)
            out[at++] = static_cast<std::uint8_t>(t[i]);
    };
    const std::uint32_t r = static_cast<std::uint32_t>(rate);
    tag("RIFF");
    put(36 + bytes, 4);
    tag("WAVE");
    tag("fmt ");
    put(16, 4);
    put(1, 2); // PCM
    put(2, 2); // stereo
    put(r, 4);
    put(r * 4, 4); // bytes per second
    put(4, 2);     // bytes per sample frame
    put(16, 2);    // bits
    tag("data");
    put(bytes, 4);
    for (std::int16_t s : pcm)
        put(static_cast<std::uint16_t>(s), 2);
    return out;
}

} // namespace knot
