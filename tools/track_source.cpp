// Loading the demo's tracks.
#include "tools/track_source.hpp"
#include "splines/shown_path.hpp"

#include "tools/input_file.hpp"

#include <cstdio>
#include <stdexcept>

namespace knot::cli {

namespace {

// "fade, light.dir and 3 more".
std::string some_names(const std::vector<std::string>& names) {
    std::string out;
    const std::size_t shown = names.size() <= 6 ? names.size() : 4;
    for (std::size_t i = 0; i < shown; ++i)
        out += (i == 0 ? "" : ", ") + names[i];
    if (shown < names.size()) out += " and " + std::to_string(names.size() - shown) + " more";
    return out;
}

// The built-in tracks, parsed once.
const TrackSet& builtin_tracks() {
    static const TrackSet set = [] {
        const std::vector<TrackSpec> schema = demo_schema();
        ParsedTracks parsed = parse_track_file(default_tracks_text(), kDefaultTracksName, &schema);
        if (!parsed.ok())
            throw std::logic_error("the built-in tracks do not parse: " +
                                   parsed.diagnostics[0].text());
        return std::move(parsed.set);
    }();
    return set;
}

} // namespace

bool read_track_text(const std::string& path, std::string& text, std::string& why) {
    return read_input_file(path, kMaxTrackFileBytes, "track file", text, why);
}

LoadOutcome load_demo(const std::string& path, const UserTextures& textures) {
    LoadOutcome out;
    out.name = path.empty() ? std::string(kDefaultTracksName) : shown_path(path);
    TrackSet set;
    try {
        set = builtin_tracks();
    } catch (const std::exception& e) {
        out.errors.push_back(std::string(kDefaultTracksName) + ": error: " + e.what());
        return out;
    }
    out.total_tracks = static_cast<int>(set.tracks.size());
    if (!path.empty()) {
        std::string text, why;
        if (!read_track_text(path, text, why)) {
            out.errors.push_back(out.name + ": error: cannot read the track file: " + why);
            return out;
        }
        // The file gives any of the demo's tracks; the others stay the demo's own.
        const std::vector<TrackSpec> schema = demo_schema();
        ParsedTracks parsed = parse_track_file(text, path, &schema, MissingTracks::allowed);
        for (const Diagnostic& d : parsed.diagnostics)
            out.errors.push_back(d.text());
        if (!out.errors.empty()) return out;
        for (Track& t : parsed.set.tracks) {
            out.from_file.push_back(t.name);
            set.tracks[static_cast<std::size_t>(set.find(t.name))] = std::move(t);
        }
        set.timeline = parsed.set.timeline;
        if (static_cast<int>(out.from_file.size()) < out.total_tracks) {
            const std::size_t n = out.from_file.size();
            const int rest = out.total_tracks - static_cast<int>(n);
            out.note = n == 0 ? out.name + ": note: no tracks in this file; all " +
                                    std::to_string(rest) + " are the built-in ones"
                              : out.name + ": note: " + std::to_string(n) + " of " +
                                    std::to_string(out.total_tracks) + " tracks from this file (" +
                                    some_names(out.from_file) + "), the other " +
                                    std::to_string(rest) +
                                    " built in (knot tracks list shows them all)";
        }
    }

    LoadedDemo loaded;
    loaded.tracks = std::move(set);
    try {
        loaded.demo = make_demo(loaded.tracks, textures);
    } catch (const std::exception& e) {
        out.errors.push_back(out.name + ": error: " + e.what());
        return out;
    }
    for (const Track& t : loaded.tracks.tracks)
        out.key_count += static_cast<int>(t.keys.size());
    out.loaded = std::move(loaded);
    return out;
}

LoadedDemo load_demo_or_fail(const std::string& path, const UserTextures& textures) {
    LoadOutcome out = load_demo(path, textures);
    if (out.loaded && !out.note.empty()) std::fprintf(stderr, "%s\n", out.note.c_str());
    return loaded_or_fail(std::move(out));
}

LoadedDemo loaded_or_fail(LoadOutcome out) {
    if (out.loaded) return std::move(*out.loaded);
    for (const std::string& e : out.errors)
        std::fprintf(stderr, "%s\n", e.c_str());
    // One error is its own line (it names the file); several get a count.
    const std::size_t n = out.errors.size();
    throw TracksFailed(n == 1
                           ? std::string()
                           : std::to_string(n) + " errors in " + out.name + "; nothing was done");
}

} // namespace knot::cli
