// libFuzzer entry point: arbitrary bytes as a Rocket .track file. Whatever
// reads cleanly must write back to the same bytes, and importing it as a new
// knot track must stay defined.
#include "splines/rocket_map.hpp"
#include "splines/rocket_track_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    knot::RocketTrack t;
    t.name = "fuzz.x";
    std::string why;
    if (!knot::read_rocket_track({data, size}, t, why)) {
        if (why.empty() || !t.keys.empty()) std::abort();
        return 0;
    }
    const std::vector<std::uint8_t> back = knot::write_rocket_track(t);
    if (back != std::vector<std::uint8_t>(data, data + size)) std::abort();
    (void)knot::import_rocket(knot::TrackSet{}, {t}, knot::Timeline{});
    return 0;
}
