// libFuzzer entry point: arbitrary bytes as a --music file, through the
// whole of decode_music: the format told from the first bytes, then WAV
// (SDL2), Ogg Vorbis (knot's page check, then stb_vorbis) or a module
// (libxmp), to 48000 Hz stereo. A refusal is one line naming the file.
#include "tools/music_file.hpp"
#include "tools/pcm.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace knot::cli;
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    constexpr std::int64_t kSeconds =
        5; // shorter music than knot's own limit: more inputs a second
    try {
        const MusicFile m = decode_music("fuzz.music", bytes, kSeconds);
        if (m.pcm.empty() || m.pcm.size() % 2 != 0 ||
            m.pcm.size() > static_cast<std::size_t>(2 * kSeconds * kMusicRate))
            std::abort();
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        if (what.rfind("fuzz.music: ", 0) != 0 || what.find('\n') != std::string::npos)
            std::abort();
    }
    return 0;
}
