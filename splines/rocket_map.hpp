// GNU Rocket's view of knot tracks: a knot track of n dimensions is n Rocket
// tracks (NAME, or NAME.x .. NAME.w, or NAME.0 .. NAME.7), Rocket rows are
// frames through the timeline's rows per second, Rocket values are real units
// (raw / 2^q, degrees for angle tracks) and Rocket's four key types are knot
// kinds. Both directions report what they could not carry, never dropping a
// key silently. Used by the .rocket/.track files and by live editing.
#pragma once

#include "splines/track.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace knot {

// A Rocket key: a row, a float value in real units, a type 0..3.
struct RocketKey {
    std::int64_t row = 0;
    float value = 0;
    std::uint8_t type = 0;
    friend bool operator==(const RocketKey&, const RocketKey&) = default;
};

// Keys sorted by row, at most one a row.
struct RocketTrack {
    std::string name;
    std::vector<RocketKey> keys;
    // Where the track was read, for messages ("sync_fade.track",
    // "demo.rocket:12"); empty for an editor's track.
    std::string origin;
};

// Sets (inserts or replaces) the key at key.row: false, and nothing set, for
// a new row of a track that has kMaxKeysPerTrack keys (a track file's limit).
// Removes the key at a row (false when there was none).
bool set_rocket_key(RocketTrack& track, const RocketKey& key);
bool delete_rocket_key(RocketTrack& track, std::int64_t row);

// Rocket's key types, indexed by type number; linear stands for the track's
// rocket= kind.
inline constexpr int kRocketTypeCount = 4;
inline constexpr Interp kRocketTypes[kRocketTypeCount] = {Interp::step, Interp::linear,
                                                          Interp::smooth, Interp::ramp};
// The knot kind of a Rocket key type on a track (type 1 is track.rocket).
Interp interp_of_rocket_type(const Track& track, int type);
// The Rocket type a knot kind exports as: step 0, smooth 2, ramp 3, all others 1.
int rocket_type_of(Interp interp);

// Rocket rows are 32-bit: the last row a key may have, so that a file's row
// count (one past its last key) is 32-bit too.
inline constexpr std::int64_t kMaxRocketRow = 2147483646;

// Rows and frames: the track file's timeline (splines/timeline.hpp).
// True when frame is exactly some row's frame (row_to_frame(row) == frame),
// with row the one nearest frame / frames_per_row (with several rows a frame,
// the row a key written as rNNN came from). Otherwise false, with row the
// nearest row (halves up).
bool frame_on_row(const Timeline& clock, std::int64_t frame, std::int64_t& row);

// The Rocket names of a track's dimensions (none for an orientation track:
// it is not edited in Rocket).
std::vector<std::string> rocket_names(const Track& track);

// A Rocket value in the track's raw units, rounded to the nearest raw step
// (halves away from zero) from the float's exact value; out of range values
// are clamped and `clamped` set. value must be finite.
struct RawFromRocket {
    std::int64_t raw = 0;
    bool clamped = false;
};
RawFromRocket raw_from_rocket(const Track& track, float value);
// The nearest float to a raw value in real units.
float rocket_from_raw(const Track& track, std::int64_t raw);

// Rocket's own curve through a track's keys at a row (before the first key:
// its value, after the last: the last), in double.
double rocket_value_at(const RocketTrack& track, std::int64_t row);

// ---- knot -> Rocket -------------------------------------------------------

struct RocketExport {
    std::vector<RocketTrack> tracks; // every dimension of every track, in order
    std::vector<std::string> notes;  // what the export could not carry, one line each
    std::int64_t rows = 0;           // one past the last row with a key
};
RocketExport export_rocket(const TrackSet& set, const Timeline& clock);

// ---- Rocket -> knot -------------------------------------------------------

// The track `base` (its attributes, and its keys in dimensions the editor has
// no keys for) with the keys of `components` (one per dimension, null or empty
// for a dimension without editor keys). Rows become frames; a dimension
// without a key at some other dimension's row takes Rocket's curve there (or
// the base track's value when it has no keys at all). Keeps a base key's tcb
// parameters where the kind at its frame did not change. The result is not
// built; `replaced` is false (and the track is base) when no component has
// keys, or when none of their keys can be taken (`unusable`, with a note).
struct RocketImport {
    Track track;
    bool replaced = false;
    bool unusable = false; // it had Rocket keys, none of which knot could take
    std::vector<std::string> notes;
};
RocketImport track_from_rocket(const Track& base, std::span<const RocketTrack* const> components,
                               const Timeline& clock);

// A whole import: every track of `known` whose Rocket names appear in
// `rocket` takes their keys (the others keep theirs). `known` is all a reader
// takes (the demo refuses a file with other tracks), so Rocket tracks that
// are no dimension of a known track are left out, each group (NAME.x/.y/..
// or NAME.0 ..) with one note, or an error when NAME is a known track of
// other dimensions. Tracks come out built; a track that does not build is an
// error (named, after the origin of its Rocket tracks: "ORIGIN: error: ...")
// and left out.
struct RocketImportSet {
    TrackSet set;
    std::vector<std::string> notes;  // what was changed or could not be carried
    std::vector<std::string> errors; // tracks refused
};
RocketImportSet import_rocket(const TrackSet& known, const std::vector<RocketTrack>& rocket,
                              const Timeline& clock);

} // namespace knot
