// Loading the demo's tracks.
#include "tools/track_source.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/vfs.h>
#include <unistd.h>

namespace knot::cli {

namespace {

// procfs, sysfs and their kin: files that say they are regular but are made
// up as they are read (/proc/kmsg blocks forever; /proc/self/... changes).
bool kernel_file_system(const std::string& path) {
    struct statfs fs {};
    if (::statfs(path.c_str(), &fs) != 0) return false;
    constexpr long kProc = 0x9fa0, kSys = 0x62656572, kDebug = 0x64626720, kTrace = 0x74726163,
                   kSecurity = 0x73636673, kCgroup = 0x27e0eb, kCgroup2 = 0x63677270, kBpf = static_cast<long>(0xcafe4a11);
    const long t = static_cast<long>(fs.f_type);
    return t == kProc || t == kSys || t == kDebug || t == kTrace || t == kSecurity || t == kCgroup || t == kCgroup2 ||
           t == kBpf;
}

// "fade, light.dir and 3 more".
std::string some_names(const std::vector<std::string>& names) {
    std::string out;
    const std::size_t shown = names.size() <= 6 ? names.size() : 4;
    for (std::size_t i = 0; i < shown; ++i) out += (i == 0 ? "" : ", ") + names[i];
    if (shown < names.size()) out += " and " + std::to_string(names.size() - shown) + " more";
    return out;
}

// The built-in tracks, parsed once.
const TrackSet& builtin_tracks() {
    static const TrackSet set = [] {
        const std::vector<TrackSpec> schema = demo_schema();
        ParsedTracks parsed = parse_track_file(default_tracks_text(), kDefaultTracksName, &schema);
        if (!parsed.ok()) throw std::logic_error("the built-in tracks do not parse: " + parsed.diagnostics[0].text());
        return std::move(parsed.set);
    }();
    return set;
}

} // namespace

bool read_track_text(const std::string& path, std::string& text, std::string& why) {
    // A track file is a regular file of text: no folders, no endless devices,
    // nothing the kernel makes up as it is read.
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
    if (kernel_file_system(path)) {
        why = "it is a kernel file (/proc, /sys), not a track file";
        return false;
    }
    if (st.st_size > kMaxTrackFileBytes) {
        why = "it is larger than " + std::to_string(kMaxTrackFileBytes >> 20) + " MiB";
        return false;
    }
    // Read at most one byte past the limit: a file that grows while it is read stays bounded.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        why = std::strerror(errno);
        return false;
    }
    text.clear();
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            why = std::string("read error: ") + std::strerror(errno);
            ::close(fd);
            return false;
        }
        if (n == 0) break;
        text.append(buf, static_cast<std::size_t>(n));
        if (static_cast<long long>(text.size()) > kMaxTrackFileBytes) {
            why = "it is larger than " + std::to_string(kMaxTrackFileBytes >> 20) + " MiB";
            ::close(fd);
            return false;
        }
    }
    ::close(fd);
    return true;
}

LoadOutcome load_demo(const std::string& path) {
    LoadOutcome out;
    out.name = path.empty() ? std::string(kDefaultTracksName) : path;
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
            out.errors.push_back(path + ": error: cannot read the track file: " + why);
            return out;
        }
        // The file gives any of the demo's tracks; the others stay the demo's own.
        const std::vector<TrackSpec> schema = demo_schema();
        ParsedTracks parsed = parse_track_file(text, out.name, &schema, MissingTracks::allowed);
        for (const Diagnostic& d : parsed.diagnostics) out.errors.push_back(d.text());
        if (!out.errors.empty()) return out;
        for (Track& t : parsed.set.tracks) {
            out.from_file.push_back(t.name);
            set.tracks[static_cast<std::size_t>(set.find(t.name))] = std::move(t);
        }
        set.timeline = parsed.set.timeline;
        if (static_cast<int>(out.from_file.size()) < out.total_tracks) {
            const std::size_t n = out.from_file.size();
            const int rest = out.total_tracks - static_cast<int>(n);
            out.note = n == 0 ? path + ": note: no tracks in this file; all " + std::to_string(rest) +
                                    " are the built-in ones"
                              : path + ": note: " + std::to_string(n) + " of " + std::to_string(out.total_tracks) +
                                    " tracks from this file (" + some_names(out.from_file) + "), the other " +
                                    std::to_string(rest) + " built in (knot tracks list shows them all)";
        }
    }

    LoadedDemo loaded;
    loaded.tracks = std::make_unique<TrackSet>(std::move(set));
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
    if (out.loaded) {
        if (!out.note.empty()) std::fprintf(stderr, "%s\n", out.note.c_str());
        return std::move(*out.loaded);
    }
    for (const std::string& e : out.errors) std::fprintf(stderr, "%s\n", e.c_str());
    const std::size_t n = out.errors.size();
    throw TracksFailed(std::to_string(n) + (n == 1 ? " error" : " errors") + " in " + out.name +
                       "; nothing was done");
}

} // namespace knot::cli
