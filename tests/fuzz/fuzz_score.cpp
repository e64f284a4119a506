// libFuzzer entry point: parse arbitrary bytes as a score; whatever parses is
// laid over two short parts and a few of its frames rendered (with every
// track parameter missing, which must be a clean error, not a crash).
#include "engine/synth.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace knot::synth;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ParsedScore parsed = parse_score(text, "fuzz.score");
    if (!parsed.ok()) return 0;
    const Song song = compile_song(parsed.score, {{"title", 0, 4}, {"other", 5, 9}});
    for (std::size_t i = 1; i < song.events.size(); ++i)
        if (song.events[i].start < song.events[i - 1].start) std::abort();
    try {
        Renderer r(song, nullptr, knot::EvalMode::spline, "fuzz.score");
        std::int16_t out[kFrameValues];
        for (knot::Frame f : {0, 1, 7, 3, 12})
            r.render_frame(f, out);
    } catch (const std::runtime_error&) {
        // a track parameter with no tracks: reported, fine
    }
    return 0;
}
