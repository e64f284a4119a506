// The track file: plain text a person edits (docs/tracks.md), parsed into a
// TrackSet with every error collected as FILE:LINE:COL: error: WHAT (expected
// ...), and written back canonically (write then parse gives the same tracks).
#pragma once

#include "splines/track.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace knot {

// Caps that keep garbage input cheap: longer lines, more tracks or keys are
// reported as errors; after kMaxDiagnostics errors the parser stops.
inline constexpr std::size_t kMaxLineLength = 4096;
inline constexpr int kMaxTracks = 1024;
inline constexpr std::size_t kMaxTrackNameLength = 128;
inline constexpr int kMaxTotalKeys = 1 << 20;
inline constexpr int kMaxDiagnostics = 100;

// A track the caller (the demo) requires: its dimension count and whether
// it is an angle track (its q, for a plain track, is the file's choice).
struct TrackSpec {
    std::string name;
    int dims = 1;
    bool angle = false;
    bool orientation = false;
};

struct Diagnostic {
    std::string file;
    int line = 0;
    int column = 0;
    std::string message;
    std::string expected;
    // "FILE:LINE:COL: error: MESSAGE (expected EXPECTED)"
    std::string text() const;
};

struct ParsedTracks {
    // The tracks that parsed and built without error, in file order. Use them
    // only when ok(): a file with errors must not drive a render.
    TrackSet set;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return diagnostics.empty(); }
};

// Whether a schema's tracks must all be in the file (one error lists those
// missing), or the file may give any of them (the caller fills in the rest).
enum class MissingTracks { error, allowed };

// With a schema, every track in the file must be one of it (with its dims
// and angle flag) and, unless `missing` allows it, every track of it must be
// in the file. Without one, any track goes.
ParsedTracks parse_track_file(std::string_view text, const std::string& filename,
                              const std::vector<TrackSpec>* schema = nullptr,
                              MissingTracks missing = MissingTracks::error);

// A track name: letters, digits, '_', '.' and '-', starting with a letter or
// '_', at most 128 characters.
bool valid_track_name(std::string_view name);

// The canonical text of a set (names must be valid track names).
std::string write_track_file(const TrackSet& set);

// A raw value as the file writes it: real units for plain tracks (raw / 2^q),
// degrees for angle tracks; the shortest decimal that parses back to raw.
std::string format_value(const Track& track, std::int64_t raw);

} // namespace knot
