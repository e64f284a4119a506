// libFuzzer entry point: parse (and thereby build) arbitrary bytes as a track
// file, then write and re-parse whatever parsed cleanly; the round trip must
// hold and sampling must stay defined. Built by tests/CMakeLists.txt as
// knot_fuzz_tracks when configured with -DKNOT_FUZZ=ON (clang); scripts/fuzz runs it.
#include "splines/track_file.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::vector<knot::TrackSpec> schema = {{"camera.zoom", 1}, {"camera.pos", 3}};
    // Both with and without a schema: the schema paths report other errors.
    (void)knot::parse_track_file(text, "fuzz.tracks", &schema);
    const knot::ParsedTracks parsed = knot::parse_track_file(text, "fuzz.tracks");
    if (!parsed.ok()) return 0;
    for (const knot::Track& t : parsed.set.tracks) {
        knot::TrackValue v{};
        for (knot::Frame f : {-1000000, -1, 0, 1, 49, 50, 999, 2147483647})
            for (knot::EvalMode m : {knot::EvalMode::spline, knot::EvalMode::linear})
                knot::sample(t, f, m, v.data());
    }
    const knot::ParsedTracks again =
        knot::parse_track_file(knot::write_track_file(parsed.set), "w");
    if (!again.ok() || again.set.tracks.size() != parsed.set.tracks.size()) std::abort();
    for (std::size_t i = 0; i < again.set.tracks.size(); ++i)
        if (!knot::same_definition(again.set.tracks[i], parsed.set.tracks[i])) std::abort();
    return 0;
}
