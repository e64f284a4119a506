// Where the demo's tracks come from: the built-in text, or a track file given
// with --tracks. Shared by render, play, plot and tracks.
#pragma once

#include "effects/demo.hpp"
#include "splines/track.hpp"
#include "splines/track_file.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace knot::cli {

// Tracks bound to the demo: `tracks` is the set the demo was made from (the
// built-in tracks with a file's in their place), which the tools list, plot
// and sample. make_demo keeps a copy of its own (demo_tracks), so the demo
// never points into this one and a LoadedDemo moves freely.
struct LoadedDemo {
    TrackSet tracks;
    DemoPtr demo;
};

struct LoadOutcome {
    std::optional<LoadedDemo> loaded; // set when there were no errors
    std::vector<std::string> errors;  // one line each: FILE:LINE:COL: error: ... (expected ...)
    std::string name; // the file name as shown (shown_path), or the built-in tracks'
    int key_count = 0;
    // A file gives any of the demo's tracks; the rest are the built-in ones.
    std::vector<std::string> from_file; // the tracks the file gave, in file order
    int total_tracks = 0;               // the demo's
    std::string note; // "FILE: note: 3 of 32 tracks from this file (...)": when not all
};

// path empty: the built-in tracks. Otherwise the built-in tracks with those
// the file gives in their place (a file need not give all of them). Never
// throws for a bad or unreadable file: every problem is one line of errors.
// `textures` replace the demo's own in the slots they name.
LoadOutcome load_demo(const std::string& path, const UserTextures& textures = {});

// The text of a track file; false with a reason for a folder, a device, a
// kernel file (/proc, /sys), a file over kMaxTrackFileBytes or a read error.
inline constexpr long long kMaxTrackFileBytes = 16LL << 20;
bool read_track_text(const std::string& path, std::string& text, std::string& why);

// A track file with errors: every diagnostic is already printed on stderr;
// what() is the summary to print after them, empty for a single error.
struct TracksFailed : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// load_demo, printing the note (if any) or every error on stderr, and
// throwing TracksFailed ("N errors in FILE; nothing was done", or nothing
// more for one error) on errors.
LoadedDemo load_demo_or_fail(const std::string& path, const UserTextures& textures = {});

// The demo an outcome loaded (its note not printed: for a command that says
// where each track is from itself), or its errors as load_demo_or_fail's.
LoadedDemo loaded_or_fail(LoadOutcome out);

} // namespace knot::cli
