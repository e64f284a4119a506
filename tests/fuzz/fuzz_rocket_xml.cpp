// libFuzzer entry point: arbitrary bytes as a .rocket project. Whatever reads
// cleanly must write and read back to the same tracks, and importing it into
// knot tracks (rounding, clamping, building; the grouping of the tracks left
// out) must stay defined: every other Rocket track is a 1D knot track of
// the same name, q from the name's length.
#include "splines/rocket_map.hpp"
#include "tools/rocket_xml.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    knot::cli::RocketProject p;
    std::string err;
    if (!knot::cli::read_rocket_xml(text, "fuzz.rocket", p, err)) {
        if (err.empty()) std::abort(); // a refusal always says why
        return 0;
    }
    knot::cli::RocketProject again;
    if (!knot::cli::read_rocket_xml(knot::cli::write_rocket_xml(p.tracks, p.rows), "w", again, err))
        std::abort();
    if (again.tracks.size() != p.tracks.size()) std::abort();
    for (std::size_t i = 0; i < p.tracks.size(); ++i)
        if (again.tracks[i].name != p.tracks[i].name || again.tracks[i].keys != p.tracks[i].keys)
            std::abort();
    knot::TrackSet known;
    for (std::size_t i = 0; i < p.tracks.size(); i += 2) {
        knot::Track base;
        base.name = p.tracks[i].name;
        base.q = static_cast<int>(base.name.size() % 16);
        base.default_interp = base.rocket;
        known.tracks.push_back(base);
    }
    (void)knot::import_rocket(known, p.tracks, knot::Timeline{});
    return 0;
}
