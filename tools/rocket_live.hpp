// Live editing: the editor's Rocket tracks applied to knot's tracks. Each
// knot track is its dimensions' Rocket tracks; when one of them changes, just
// that knot track is rebuilt from the editor's keys (splines/rocket_map.hpp)
// and replaces the playing one, unless it does not build (a key that would
// overshoot the 16-bit range): then the error is reported and the last good
// track stays. A track the editor has no keys for keeps the file's keys.
#pragma once

#include "splines/rocket_map.hpp"
#include "splines/track.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace knot::cli {

struct RocketApplied {
    std::vector<std::size_t> replaced; // indices of knot tracks now playing editor keys
    std::vector<std::string> messages; // one line each: refusals, clamped values
    bool error = false;                // a track was refused
};

class RocketLive {
  public:
    RocketLive(const TrackSet& file_tracks, Timeline clock);

    // The Rocket track names to ask the editor for, in order.
    const std::vector<std::string>& names() const { return names_; }
    const Timeline& clock() const { return clock_; }

    // Rebuilds the knot tracks of the changed Rocket tracks (indices into
    // names()) from `editor` (the keys per name) and writes each one that
    // builds into live.tracks at the same index.
    RocketApplied apply(const std::vector<RocketTrack>& editor,
                        const std::vector<std::size_t>& changed, TrackSet& live);

    // The track file was reloaded: its tracks (and timeline) are the new
    // base, and the editor's keys are applied on top of them again.
    RocketApplied rebase(const TrackSet& file_tracks, const std::vector<RocketTrack>& editor,
                         TrackSet& live);

  private:
    TrackSet base_;
    Timeline clock_;
    std::vector<std::string> names_;
    std::vector<std::size_t> owner_; // Rocket track -> knot track
    std::vector<std::size_t> first_; // knot track -> its first Rocket track
    // knot track -> the notes its last rebuild gave: a note (a clamped value)
    // is shown when it first appears, not again each time another key of the
    // track changes.
    std::vector<std::vector<std::string>> told_;
};

// SAVE_TRACKS: writes live in knot's format to path atomically; returns the
// line to show ("rocket: saved 32 tracks to /abs/knot.tracks"). Throws
// std::runtime_error when the file cannot be written.
std::string save_rocket_tracks(const TrackSet& live, const std::string& path);

} // namespace knot::cli
