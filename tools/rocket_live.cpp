// Applying the editor's keys to knot's tracks, one knot track at a time.
#include "tools/rocket_live.hpp"

#include "engine/atomic_file.hpp"
#include "splines/track_file.hpp"

#include <algorithm>
#include <filesystem>
#include <string_view>

namespace knot::cli {

namespace {

// A note without the count of more like it (splines/rocket_map.cpp): a
// track whose editor adds more keys past the limit is not told again.
std::string_view without_count(std::string_view note) {
    constexpr std::string_view kEnd = " more like it)";
    if (!note.ends_with(kEnd)) return note;
    return note.substr(0, note.rfind(" (and "));
}

} // namespace

RocketLive::RocketLive(const TrackSet& file_tracks, Timeline clock)
    : base_(file_tracks), clock_(clock), told_(file_tracks.tracks.size()) {
    for (std::size_t i = 0; i < base_.tracks.size(); ++i) {
        first_.push_back(names_.size());
        for (std::string& n : rocket_names(base_.tracks[i])) {
            names_.push_back(std::move(n));
            owner_.push_back(i);
        }
    }
}

RocketApplied RocketLive::apply(const std::vector<RocketTrack>& editor,
                                const std::vector<std::size_t>& changed, TrackSet& live) {
    RocketApplied out;
    std::vector<std::size_t> tracks;
    for (std::size_t c : changed)
        if (c < owner_.size()) tracks.push_back(owner_[c]);
    std::sort(tracks.begin(), tracks.end());
    tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
    for (std::size_t k : tracks) {
        const Track& base = base_.tracks[k];
        std::vector<const RocketTrack*> comps;
        for (int d = 0; d < base.dims; ++d) {
            const std::size_t r = first_[k] + static_cast<std::size_t>(d);
            comps.push_back(r < editor.size() ? &editor[r] : nullptr);
        }
        RocketImport imp = track_from_rocket(base, comps, clock_);
        const std::vector<std::string>& told = told_[k];
        for (const std::string& n : imp.notes)
            if (std::none_of(told.begin(), told.end(), [&](const std::string& t) {
                    return without_count(t) == without_count(n);
                }))
                out.messages.push_back("rocket: " + n);
        told_[k] = imp.notes;
        const std::vector<TrackIssue> issues = try_build_track(imp.track);
        if (!issues.empty()) {
            const TrackIssue& is = issues.front();
            std::string where;
            if (is.key >= 0 && static_cast<std::size_t>(is.key) < imp.track.keys.size()) {
                const Frame f = imp.track.keys[static_cast<std::size_t>(is.key)].frame;
                where = " key at row " + std::to_string(frame_to_row(clock_, f)) + " (frame " +
                        std::to_string(f) + ")";
            }
            out.messages.push_back("rocket: track '" + base.name + "'" + where + ": " + is.message +
                                   " (expected " + is.expected + "); keeping the last good track");
            out.error = true;
            continue;
        }
        if (k < live.tracks.size() && live.tracks[k].name == base.name) {
            live.tracks[k] = std::move(imp.track);
            out.replaced.push_back(k);
        }
    }
    return out;
}

RocketApplied RocketLive::rebase(const TrackSet& file_tracks,
                                 const std::vector<RocketTrack>& editor, TrackSet& live) {
    // The same names and dimensions (the demo's schema); only keys may differ.
    base_ = file_tracks;
    clock_ = file_tracks.timeline;
    told_.resize(base_.tracks.size());
    std::vector<std::size_t> all;
    for (std::size_t r = 0; r < editor.size(); ++r)
        if (!editor[r].keys.empty()) all.push_back(r);
    return apply(editor, all, live);
}

std::string save_rocket_tracks(const TrackSet& live, const std::string& path) {
    const std::string text = write_track_file(live);
    write_file_atomic(path, std::vector<std::uint8_t>(text.begin(), text.end()));
    std::error_code ec;
    const std::filesystem::path abs = std::filesystem::absolute(path, ec);
    return "rocket: saved " + std::to_string(live.tracks.size()) + " tracks to " +
           (ec ? path : abs.lexically_normal().string());
}

} // namespace knot::cli
