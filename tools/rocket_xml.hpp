// Rocket editor project files (.rocket, XML): written in the Qt editor's
// format, <sync rows="N"><tracks><track name=".."><key row= value=
// interpolation=/>..</track></tracks></sync>, and read in that format or in
// emoon's RocketEditor format (<rootElement><tracks rows= rowsPerBeat=
// beatsPerMin=>.., or <tracks ..> at the root in files before 2014). Parsed
// with expat, so a malformed file is one error naming its line and column.
#pragma once

#include "splines/rocket_map.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace knot::cli {

struct RocketProject {
    std::vector<RocketTrack> tracks;  // in file order, keys sorted by row
    std::int64_t rows = 0;            // the rows= attribute (0 when absent)
    std::optional<int> rows_per_beat; // RocketEditor only
    std::optional<int> bpm;           // RocketEditor only
};

// The Qt editor's XML for these tracks.
std::string write_rocket_xml(const std::vector<RocketTrack>& tracks, std::int64_t rows);

// Parses a project; false with one line "FILE:LINE:COL: error: WHAT (expected
// ...)" for malformed XML, an unknown root, a missing or bad attribute, a
// duplicate track or row, or more than kMaxRocketXmlKeys keys in a track.
inline constexpr int kMaxRocketXmlKeys = 65536;
bool read_rocket_xml(std::string_view text, const std::string& file, RocketProject& out,
                     std::string& error);

// A float as the shortest text that reads back to the same float ("0.1", "-2.5").
std::string rocket_float_text(float v);

} // namespace knot::cli
