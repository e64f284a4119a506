// libFuzzer entry point: arbitrary bytes as a Rocket .track file. Whatever
// reads cleanly must write back to the same bytes, and importing it into a
// knot track (q from the data's first byte, so every scale is tried) must
// stay defined.
#include "splines/rocket_map.hpp"
#include "splines/rocket_track_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    knot::RocketTrack t;
    t.name = "fuzz";
    std::string why;
    if (!knot::read_rocket_track({data, size}, t, why)) {
        if (why.empty() || !t.keys.empty()) std::abort();
        return 0;
    }
    const std::vector<std::uint8_t> back = knot::write_rocket_track(t);
    if (back != std::vector<std::uint8_t>(data, data + size)) std::abort();
    knot::TrackSet known;
    knot::Track base;
    base.name = t.name;
    base.q = size > 0 ? data[0] % 16 : 8;
    base.default_interp = base.rocket;
    known.tracks.push_back(base);
    (void)knot::import_rocket(known, {t}, knot::Timeline{});
    return 0;
}
