// Loading a --music file: read it (bounded), tell its format from its first
// bytes, decode it whole to 48000 Hz stereo, and serve it as a Soundtrack.
#include "tools/music_file.hpp"

#include "engine/synth.hpp"
#include "splines/shown_path.hpp"
#include "tools/input_file.hpp"
#include "tools/music_decoders.hpp"
#include "tools/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <new>
#include <stdexcept>

namespace knot::cli {

namespace {

// "3:12" (minutes:seconds, rounded down) of a length in sample frames.
std::string duration(std::int64_t frames) {
    const std::int64_t s = frames / kMusicRate;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld:%02lld", static_cast<long long>(s / 60),
                  static_cast<long long>(s % 60));
    return buf;
}

std::string base_name(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The module's title, printable and trimmed (a title is 20 to 32 bytes of
// whatever the tracker left there).
std::string clean_title(const std::string& title) {
    std::string out;
    for (const char c : title)
        out += (c >= 32 && c < 127) ? c : ' ';
    const std::size_t b = out.find_first_not_of(' '), e = out.find_last_not_of(' ');
    return b == std::string::npos ? "" : out.substr(b, e - b + 1);
}

// "XM" from libxmp's "Fast Tracker II (XM)", else the name libxmp gives.
std::string module_kind(const std::string& type, const std::string& path) {
    std::string ext = base_name(path);
    const std::size_t dot = ext.find_last_of('.');
    ext = dot == std::string::npos ? "" : ext.substr(dot + 1);
    for (char& c : ext)
        c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
    for (const char* known : {"MOD", "XM", "S3M", "IT"})
        if (ext == known) return ext;
    return clean_title(type).empty() ? "tracker" : clean_title(type);
}

// Each video frame's position: the tick that sounds at the frame's first sample.
std::vector<MusicPosition> frame_positions(const std::vector<ModuleTick>& ticks,
                                           std::int64_t frames) {
    std::vector<MusicPosition> out;
    std::size_t t = 0;
    for (std::int64_t k = 0; k * synth::kSamplesPerFrame < frames; ++k) {
        const std::int64_t sample = k * synth::kSamplesPerFrame;
        while (t + 1 < ticks.size() && ticks[t + 1].sample <= sample)
            ++t;
        const ModuleTick& m = ticks[t];
        out.push_back({(m.rows - 1) / 4, m.row, m.order, m.bpm, m.speed});
    }
    return out;
}

// On a terminal, "decoding the music file song.xm ..." on stderr while the
// file decodes (a long module takes seconds, before any progress bar), then
// erased: what follows (a bar, the summary, an error) has the line.
class DecodingNote {
  public:
    explicit DecodingNote(const std::string& path) {
        if (!stderr_is_terminal()) return;
        const std::string note = "decoding the music file " + shown_path(base_name(path)) + " ...";
        width_ = static_cast<int>(note.size());
        std::fprintf(stderr, "%s", note.c_str());
        std::fflush(stderr);
    }
    DecodingNote(const DecodingNote&) = delete;
    DecodingNote& operator=(const DecodingNote&) = delete;
    ~DecodingNote() {
        if (width_ == 0) return;
        std::fprintf(stderr, "\r%*s\r", width_, "");
        std::fflush(stderr);
    }

  private:
    int width_ = 0;
};

class MusicSoundtrack final : public Soundtrack {
  public:
    explicit MusicSoundtrack(std::shared_ptr<const MusicFile> music) : music_(std::move(music)) {}
    void render_frame(Frame k, std::int16_t* out) override {
        std::fill(out, out + synth::kFrameValues, std::int16_t{0});
        if (k < 0) return;
        const std::int64_t at = std::int64_t{k} * synth::kFrameValues;
        const std::int64_t size = static_cast<std::int64_t>(music_->pcm.size());
        if (at >= size) return;
        const std::int64_t n = std::min<std::int64_t>(synth::kFrameValues, size - at);
        std::copy_n(music_->pcm.begin() + at, n, out);
    }
    MusicPosition position(Frame k) const override {
        const auto& f = music_->frames;
        if (f.empty()) return {};
        return f[static_cast<std::size_t>(
            std::clamp<std::int64_t>(k, 0, static_cast<std::int64_t>(f.size()) - 1))];
    }
    std::string describe() const override { return music_->summary; }

  private:
    std::shared_ptr<const MusicFile> music_;
};

} // namespace

MusicFile load_music_file(const std::string& path) {
    try {
        std::string bytes, why;
        if (!read_input_file(path, kMaxMusicFileBytes, "music file", bytes, why))
            throw std::runtime_error(shown_path(path) + ": cannot read the music file: " + why);
        return decode_music(path, bytes);
    } catch (const std::bad_alloc&) { // a memory limit (ulimit -v) lower than the file needs
        throw std::runtime_error(shown_path(path) +
                                 ": not enough memory to read and decode the music file");
    }
}

MusicFile decode_music(const std::string& path, const std::string& bytes,
                       std::int64_t max_seconds) {
    const std::int64_t max_frames = max_seconds * kMusicRate;
    if (bytes.empty()) throw std::runtime_error(shown_path(path) + ": the music file is empty");
    MusicFile music;
    music.path = path;
    std::string what;
    try {
        if (looks_like_wav(bytes)) {
            DecodedSound wav = decode_wav(bytes, max_frames + 1);
            music.pcm = std::move(wav.pcm);
            what = "WAV, " + std::to_string(wav.rate) + " Hz " +
                   (wav.channels == 1   ? "mono"
                    : wav.channels == 2 ? "stereo"
                                        : std::to_string(wav.channels) + " channels");
        } else if (looks_like_ogg(bytes)) {
            DecodedSound ogg = decode_ogg(bytes, max_frames + 1);
            music.pcm = std::move(ogg.pcm);
            what = "Ogg Vorbis, " + std::to_string(ogg.rate) + " Hz";
        } else if (looks_like_module(bytes)) {
            ModuleMusic module = decode_module(bytes, max_frames + 1);
            music.pcm = std::move(module.pcm);
            const std::string title = clean_title(module.title);
            what = module_kind(module.type, path) + " module" +
                   (title.empty() ? "" : " '" + title + "'");
            music.frames =
                frame_positions(module.ticks, static_cast<std::int64_t>(music.pcm.size() / 2));
        } else {
            throw std::runtime_error(
                "not a music file knot reads (WAV, Ogg Vorbis, or a MOD, XM, S3M or IT module)");
        }
    } catch (const std::runtime_error& e) {
        throw std::runtime_error(shown_path(path) + ": " + e.what());
    }
    std::int64_t frames = static_cast<std::int64_t>(music.pcm.size() / 2);
    if (frames == 0)
        throw std::runtime_error(shown_path(path) + ": the music file holds no sound (" + what +
                                 ")");
    if (frames > max_frames) {
        music.cut = true;
        frames = max_frames;
        music.pcm.resize(static_cast<std::size_t>(2 * frames));
        music.frames.resize(std::min(music.frames.size(),
                                     static_cast<std::size_t>(frames / synth::kSamplesPerFrame)));
    }
    music.summary =
        shown_path(base_name(path)) + ": " + what + ", " + duration(frames) +
        (music.cut ? " (cut at " + duration(max_frames) + ", the longest knot plays)" : "");
    return music;
}

std::shared_ptr<const MusicFile> load_music(const std::string& path) {
    static std::mutex lock;
    static std::shared_ptr<const MusicFile> last;
    const std::lock_guard<std::mutex> hold(lock);
    if (last && last->path == path) return last;
    const DecodingNote note(path);
    last = std::make_shared<const MusicFile>(load_music_file(path));
    return last;
}

std::unique_ptr<Soundtrack> make_music_soundtrack(std::shared_ptr<const MusicFile> music) {
    return std::make_unique<MusicSoundtrack>(std::move(music));
}

} // namespace knot::cli
