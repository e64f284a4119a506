// Channels and rate of decoded sound to the soundtrack's 48000 Hz stereo.
#include "tools/pcm.hpp"

#include <algorithm>
#include <stdexcept>

namespace knot::cli {

namespace {

// floor(num / den + 1/2) for den > 0, num of either sign.
std::int64_t round_div(std::int64_t num, std::int64_t den) {
    const std::int64_t twice = 2 * num + den; // floor((2 num + den) / (2 den))
    const std::int64_t q = twice / (2 * den);
    return (twice % (2 * den) < 0) ? q - 1 : q;
}

} // namespace

std::vector<std::int16_t> to_soundtrack_pcm(const Pcm& in, std::int64_t max_frames) {
    if (in.rate <= 0 || in.channels <= 0)
        throw std::logic_error("to_soundtrack_pcm: no rate or channels");
    const std::int64_t ch = in.channels;
    const std::int64_t frames = static_cast<std::int64_t>(in.samples.size()) / ch;
    const auto side = [&](std::int64_t n, int s) { // sample s (0 left, 1 right) of source frame n
        const std::int64_t c = ch == 1 ? 0 : s;
        return std::int64_t{in.samples[static_cast<std::size_t>(n * ch + c)]};
    };
    // frames < 2^31 and rates < 2^31 (the callers' limits), so frames * 48000 fits.
    std::int64_t out_frames = in.rate == kMusicRate ? frames : frames * kMusicRate / in.rate;
    out_frames = std::min(out_frames, max_frames);
    std::vector<std::int16_t> out(
        static_cast<std::size_t>(std::max<std::int64_t>(out_frames, 0) * 2));
    for (std::int64_t i = 0; i < out_frames; ++i) {
        const std::int64_t p = i * in.rate; // the source position times 48000
        const std::int64_t n = p / kMusicRate, f = p % kMusicRate;
        const std::int64_t next = std::min(n + 1, frames - 1);
        for (int s = 0; s < 2; ++s) {
            const std::int64_t v = f == 0 ? side(n, s) * kMusicRate
                                          : side(n, s) * (kMusicRate - f) + side(next, s) * f;
            out[static_cast<std::size_t>(2 * i + s)] =
                static_cast<std::int16_t>(round_div(v, kMusicRate));
        }
    }
    return out;
}

} // namespace knot::cli
