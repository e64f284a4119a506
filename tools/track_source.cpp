// Loading the demo's tracks.
#include "tools/track_source.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sys/stat.h>
#include <sstream>

namespace knot::cli {

bool read_track_text(const std::string& path, std::string& text, std::string& why) {
    // A track file is a regular file of text: no folders, no endless devices.
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        why = std::strerror(errno);
        return false;
    }
    if (S_ISDIR(st.st_mode)) {
        why = "it is a folder";
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        why = "it is not a regular file";
        return false;
    }
    if (st.st_size > kMaxTrackFileBytes) {
        why = "it is larger than " + std::to_string(kMaxTrackFileBytes >> 20) + " MiB";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        why = std::strerror(errno);
        return false;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) {
        why = "read error";
        return false;
    }
    text = ss.str();
    return true;
}

LoadOutcome load_demo(const std::string& path) {
    LoadOutcome out;
    out.name = path.empty() ? std::string(kDefaultTracksName) : path;
    std::string text;
    if (path.empty()) {
        text = std::string(default_tracks_text());
    } else {
        std::string why;
        if (!read_track_text(path, text, why)) {
            out.errors.push_back(path + ": error: cannot read the track file: " + why);
            return out;
        }
    }
    const std::vector<TrackSpec> schema = demo_schema();
    ParsedTracks parsed = parse_track_file(text, out.name, &schema);
    for (const Diagnostic& d : parsed.diagnostics) out.errors.push_back(d.text());
    if (!out.errors.empty()) return out;

    LoadedDemo loaded;
    loaded.tracks = std::make_unique<TrackSet>(std::move(parsed.set));
    try {
        loaded.demo = make_demo(*loaded.tracks);
    } catch (const std::exception& e) {
        out.errors.push_back(out.name + ": error: " + e.what());
        return out;
    }
    for (const Track& t : loaded.tracks->tracks) out.key_count += static_cast<int>(t.keys.size());
    out.loaded = std::move(loaded);
    return out;
}

LoadedDemo load_demo_or_fail(const std::string& path) {
    LoadOutcome out = load_demo(path);
    if (out.loaded) return std::move(*out.loaded);
    for (const std::string& e : out.errors) std::fprintf(stderr, "%s\n", e.c_str());
    const std::size_t n = out.errors.size();
    throw TracksFailed(std::to_string(n) + (n == 1 ? " error" : " errors") + " in " + out.name +
                       "; nothing was done");
}

} // namespace knot::cli
