// libFuzzer entry point: arbitrary bytes as a WAV file (SDL2's loader, then
// knot's sample conversion and resampling to 48000 Hz stereo). A refusal must
// be a std::runtime_error with a reason; whatever loads must convert within
// the frame limit.
#include "tools/music_decoders.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace knot::cli;
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    if (!looks_like_wav(bytes)) return 0;            // not "RIFF....WAVE": the music fuzzer's part
    constexpr std::int64_t kFrames = 5 * kMusicRate; // 5 s: more inputs a second
    try {
        const DecodedSound wav = decode_wav(bytes, kFrames + 1);
        if (wav.rate <= 0 || wav.channels <= 0 || wav.pcm.size() % 2 != 0 ||
            wav.pcm.size() > 2 * (kFrames + 1))
            std::abort();
    } catch (const std::runtime_error& e) {
        if (std::string(e.what()).empty()) std::abort();
    }
    return 0;
}
