// The player's state and what its keys do, without SDL (see player_state.hpp).
#include "tools/player_state.hpp"
#include "splines/shown_path.hpp"

#include "engine/atomic_file.hpp"
#include "engine/draw2d.hpp"
#include "engine/fixed_math.hpp"
#include "engine/font8x8.hpp"
#include "engine/png.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>

namespace knot::cli {

namespace {

constexpr long long kWatchMs = 250;
constexpr int kRowH = kGlyphSize + 1; // a text row of the HUD and the messages
const char* const kDefaultShotsDir = "out/screenshots";

// The file's modification time, or -1 when it cannot be read.
long long file_mtime_ns(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return -1;
    return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

std::string fixed3(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

void seek(PlayerState& s, Frame delta, ClockSource& clock) {
    const Frame f = s.frame + delta;
    s.frame = f < 0 ? 0 : f >= s.frame_count ? s.frame_count - 1 : f;
    clock.seeked(s.frame);
}

void set_paused(PlayerState& s, bool paused, ClockSource& clock) {
    if (s.paused == paused) return;
    s.paused = paused;
    clock.pause_changed(paused);
}

// Lines of at most `width` characters.
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < text.size(); i += width)
        lines.push_back(text.substr(i, width));
    if (lines.empty()) lines.emplace_back();
    return lines;
}

// c over the frame's pixel with weight alpha (Q8: kFactorOne is c itself).
Pixel blend(Pixel under, Pixel c, int alpha) {
    auto ch = [&](int shift) {
        const int a = static_cast<int>((under >> shift) & 255u),
                  b = static_cast<int>((c >> shift) & 255u);
        return a + (((b - a) * alpha) >> kFactorShift);
    };
    return rgb(ch(16), ch(8), ch(0));
}

void blend_rect(Framebuffer& fb, int x0, int y0, int w, int h, Pixel c, int alpha) {
    for (int y = std::max(0, y0); y < std::min(kScreenH, y0 + h); ++y)
        for (int x = std::max(0, x0); x < std::min(kScreenW, x0 + w); ++x) {
            Pixel& p = fb.color[static_cast<std::size_t>(y * kScreenW + x)];
            p = blend(p, c, alpha);
        }
}

// draw_text with the ink blended over the picture, so text fades with its box.
void blend_text(Framebuffer& fb, int x0, int y0, const std::string& text, Pixel ink, int alpha) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const Glyph g = glyph(text[i]);
        for (int row = 0; row < kGlyphSize; ++row)
            for (int col = 0; col < kGlyphSize; ++col) {
                const int x = x0 + static_cast<int>(i) * kGlyphSize + col, y = y0 + row;
                if ((g[static_cast<std::size_t>(row)] & (0x80 >> col)) == 0 || x < 0 || y < 0 ||
                    x >= kScreenW || y >= kScreenH)
                    continue;
                Pixel& p = fb.color[static_cast<std::size_t>(y * kScreenW + x)];
                p = blend(p, ink, alpha);
            }
    }
}

void draw_messages(const PlayerState& s, long long now_ms, Framebuffer& fb) {
    struct Row {
        std::string text;
        const Message* m;
    };
    std::vector<Row> rows;
    for (const Message& m : s.messages)
        for (std::string& line : wrap(m.text, kScreenW / kGlyphSize))
            rows.push_back({std::move(line), &m});
    int y = kScreenH - static_cast<int>(rows.size()) * kRowH - 2;
    for (const Row& r : rows) {
        const int alpha = message_alpha(*r.m, now_ms);
        if (alpha > 0) {
            const Pixel back = r.m->error ? rgb(60, 0, 0) : rgb(0, 0, 40);
            const Pixel ink = r.m->error ? rgb(255, 200, 200) : rgb(200, 230, 255);
            blend_rect(fb, 0, y, kScreenW, kRowH + (&r == &rows.back() ? 2 : 0), back, alpha);
            blend_text(fb, 0, y + 1, r.text, ink, alpha);
        }
        y += kRowH;
    }
}

void draw_hud(const PlayerState& s, Framebuffer& fb) {
    const std::vector<std::string> lines = hud_lines(s);
    int w = 0;
    for (const std::string& l : lines)
        w = std::max(w, text_width(l));
    fill_rect(fb, 0, 0, w + 4, static_cast<int>(lines.size()) * kRowH + 3, rgb(0, 0, 0));
    for (std::size_t i = 0; i < lines.size(); ++i)
        draw_text(fb, 2, 2 + static_cast<int>(i) * kRowH, lines[i], rgb(255, 255, 160));
}

} // namespace

WallClock::WallClock(std::function<std::uint64_t()> c, std::uint64_t f)
    : counter(std::move(c)), frequency(f), last(counter()) {}

Frame WallClock::tick(Frame current, bool paused, Frame frame_count) {
    const std::uint64_t now = counter();
    const std::uint64_t elapsed = now - last;
    last = now;
    if (paused) return current;
    pending += elapsed * kFramesPerSecond;
    const std::uint64_t cap = frequency * kFramesPerSecond;
    if (pending > cap) pending = cap;
    Frame f = current;
    while (pending >= frequency) {
        pending -= frequency;
        f = f + 1 < frame_count ? f + 1 : 0;
    }
    return f;
}

void WallClock::seeked(Frame) {
    pending = 0;
}

void WallClock::pause_changed(bool paused) {
    last = counter();
    if (paused) pending = 0;
}

Frame ExternalClock::tick(Frame current, bool, Frame frame_count) {
    if (!position) return current;
    const Frame f = *position;
    return f < 0 ? 0 : f >= frame_count ? frame_count - 1 : f;
}

int message_alpha(const Message& m, long long now_ms) {
    const long long age = now_ms - m.born_ms;
    if (age < m.hold_ms) return kFactorOne;
    if (age >= m.hold_ms + kFadeMs) return 0;
    return static_cast<int>(kFactorOne - (age - m.hold_ms) * kFactorOne / kFadeMs);
}

PlayerState make_player_state(const PlayArgs& args) {
    PlayerState s;
    s.args = args;
    s.frame_count = demo_frame_count();
    s.mode = args.interp == "linear" ? EvalMode::linear : EvalMode::spline;
    s.falcon = args.falcon;
    s.loaded = load_demo_or_fail(args.tracks, args.textures);
    s.sound = make_soundtrack(*s.loaded.demo, s.mode, args.music);
    if (!args.tracks.empty()) s.mtime_ns = file_mtime_ns(args.tracks);
    s.shots_dir = args.shots.empty() ? kDefaultShotsDir : args.shots;
    return s;
}

void post(PlayerState& s, std::string text, bool error, long long now_ms) {
    s.messages.push_back({std::move(text), error, now_ms, error ? kErrorHoldMs : kNoteHoldMs});
    if (s.messages.size() > static_cast<std::size_t>(kMaxMessages))
        s.messages.erase(s.messages.begin(), s.messages.end() - kMaxMessages);
    s.dirty = true;
}

bool expire_messages(PlayerState& s, long long now_ms) {
    const auto gone = std::remove_if(s.messages.begin(), s.messages.end(), [&](const Message& m) {
        return message_alpha(m, now_ms) == 0;
    });
    const bool changed = gone != s.messages.end();
    s.messages.erase(gone, s.messages.end());
    s.dirty |= changed;
    return changed;
}

bool messages_fading(const PlayerState& s, long long now_ms) {
    for (const Message& m : s.messages) {
        const int a = message_alpha(m, now_ms);
        if (a > 0 && a < kFactorOne) return true;
    }
    return false;
}

bool apply(PlayerState& s, Action a, ClockSource& clock, long long now_ms) {
    s.dirty = true;
    switch (a) {
    case Action::quit:
        s.quit = true;
        break;
    case Action::toggle_pause:
        set_paused(s, !s.paused, clock);
        break;
    case Action::back_second:
        seek(s, -kFramesPerSecond, clock);
        break;
    case Action::forward_second:
        seek(s, kFramesPerSecond, clock);
        break;
    case Action::step_back:
        set_paused(s, true, clock);
        seek(s, -1, clock);
        break;
    case Action::step_forward:
        set_paused(s, true, clock);
        seek(s, 1, clock);
        break;
    case Action::toggle_interp:
        s.mode = s.mode == EvalMode::spline ? EvalMode::linear : EvalMode::spline;
        post(s, s.mode == EvalMode::spline ? "spline" : "linear (L: back to spline)", false,
             now_ms);
        remake_sound(s, now_ms); // the synth's music.* tracks are sampled in the mode too
        break;
    case Action::toggle_falcon:
        s.falcon = !s.falcon;
        post(s, s.falcon ? "falcon look on" : "falcon look off", false, now_ms);
        break;
    case Action::toggle_hud:
        s.hud = !s.hud;
        break;
    case Action::screenshot: {
        auto fb = std::make_unique<Framebuffer>(); // 512 KiB: not on the stack
        screenshot(s, *fb, now_ms);
        break;
    }
    case Action::reload:
        reload(s, now_ms);
        break;
    case Action::toggle_fullscreen:
        return true;
    }
    return false;
}

void advance(PlayerState& s, ClockSource& clock) {
    if (s.sound_remade) {
        s.sound_remade = false;
        clock.sound_changed(s.frame);
    }
    const Frame f = clock.tick(s.frame, s.paused, s.frame_count);
    if (f != s.frame) {
        s.frame = f;
        s.dirty = true;
    }
}

void watch_tracks(PlayerState& s, long long now_ms) {
    if (s.args.tracks.empty() || now_ms - s.last_watch_ms < kWatchMs) return;
    s.last_watch_ms = now_ms;
    const long long m = file_mtime_ns(s.args.tracks);
    if (m == s.mtime_ns) return;
    s.mtime_ns = m;
    reload(s, now_ms);
}

void remake_sound(PlayerState& s, long long now_ms) {
    if (!s.args.music.empty()) return;
    try {
        s.sound = make_soundtrack(*s.loaded.demo, s.mode, s.args.music);
        s.sound_remade = true;
    } catch (const std::exception& e) {
        post(s, std::string(e.what()) + "; the sound keeps the last good tracks", true, now_ms);
        std::fprintf(stderr, "knot play: %s\n", e.what());
    }
}

void reload(PlayerState& s, long long now_ms) {
    if (s.args.tracks.empty()) {
        post(s, "R: no --tracks file to reload (the built-in tracks are playing)", true, now_ms);
        return;
    }
    LoadOutcome out = load_demo(s.args.tracks, s.args.textures);
    // The synth binds its music.* tracks: a file it refuses is refused whole.
    std::unique_ptr<Soundtrack> sound;
    if (out.loaded && s.args.music.empty()) {
        try {
            sound = make_soundtrack(*out.loaded->demo, s.mode, s.args.music);
        } catch (const std::exception& e) {
            out.errors.push_back(e.what());
            out.loaded.reset();
        }
    }
    if (out.loaded) {
        s.loaded = std::move(*out.loaded);
        if (sound) {
            s.sound = std::move(sound);
            s.sound_remade = true;
        }
        // The old file's errors no longer apply.
        s.messages.erase(std::remove_if(s.messages.begin(), s.messages.end(),
                                        [](const Message& m) { return m.error; }),
                         s.messages.end());
        post(s, "reloaded " + out.name, false, now_ms);
        if (!out.note.empty()) post(s, out.note, false, now_ms);
        std::printf("knot play: reloaded %s\n", out.name.c_str());
        std::fflush(stdout);
        return;
    }
    // Keep the last good tracks; show the first errors and how many there are.
    for (const std::string& e : out.errors)
        std::fprintf(stderr, "%s\n", e.c_str());
    const std::size_t n = out.errors.size();
    const std::size_t shown = std::min(n, static_cast<std::size_t>(kReloadErrorsShown));
    for (std::size_t i = 0; i < shown; ++i)
        post(s, out.errors[i], true, now_ms);
    post(s,
         std::to_string(n) + (n == 1 ? " error" : " errors") +
             (n > shown ? " (" + std::to_string(n - shown) + " more on stderr)" : "") +
             "; still playing the last good tracks",
         true, now_ms);
}

void ShownFrames::update(Frame on_screen, bool paused, long long now_ms) {
    if (on_screen < 0) return;
    if (on_screen != last) {
        last = on_screen;
        counted_at = now_ms;
        ++count;
    } else if (paused && now_ms - counted_at >= 1000 / kFramesPerSecond) {
        counted_at = now_ms;
        ++count;
    }
}

void screenshot(PlayerState& s, Framebuffer& fb, long long now_ms) {
    render_frame(*s.loaded.demo, s.frame, RenderOptions{s.mode, s.falcon}, fb);
    char name[32];
    std::snprintf(name, sizeof name, "knot_%05d.png", static_cast<int>(s.frame));
    std::error_code ec;
    std::filesystem::path path = std::filesystem::path(s.shots_dir) / name;
    const std::filesystem::path full = std::filesystem::absolute(path, ec);
    if (!ec) path = full.lexically_normal();
    try {
        // Why the folder cannot be there (make_folder's words), rather than
        // the PNG's "No such file or directory".
        make_folder(s.shots_dir);
        write_png(path.string(), fb);
        post(s, "saved " + shown_path(path.string()), false, now_ms);
        std::printf("knot play: saved %s\n", shown_path(path.string()).c_str());
        std::fflush(stdout);
    } catch (const std::exception& ex) {
        post(s, ex.what(), true, now_ms);
        std::fprintf(stderr, "knot play: %s\n", ex.what());
    }
}

std::vector<std::string> hud_lines(const PlayerState& s) {
    std::vector<std::string> lines;
    const std::vector<SceneInfo>& scenes = demo_scenes();
    const int scene = scene_at(s.frame);
    const bool known = scene >= 0 && scene < static_cast<int>(scenes.size());
    const std::string current =
        known ? scenes[static_cast<std::size_t>(scene)].name : std::string();
    lines.push_back("frame " + std::to_string(s.frame) + "/" + std::to_string(s.frame_count - 1) +
                    (s.paused ? " paused" : ""));
    lines.push_back("scene " + (known ? current : std::string("?")));
    // The synth's beat and row; a module's beat, row, order and tempo; a WAV
    // or Ogg file has no position to show.
    const MusicPosition music = s.sound->position(s.frame);
    if (music.order >= 0 || s.args.music.empty())
        lines.push_back("beat " + std::to_string(music.beat) + " row " + std::to_string(music.row) +
                        (music.order >= 0 ? " order " + std::to_string(music.order) : ""));
    if (music.bpm > 0)
        lines.push_back(std::to_string(music.bpm) + " bpm speed " + std::to_string(music.speed));
    lines.push_back(std::string(s.mode == EvalMode::spline ? "spline" : "linear") +
                    (s.falcon ? " falcon" : ""));
    lines.insert(lines.end(), s.hud_extra.begin(), s.hud_extra.end());
    // The demo-wide HUD tracks, and those of the scene on screen: its camera
    // first, then the rest of its main tracks.
    auto scene_of = [&](const std::string& name) -> std::string {
        for (const SceneInfo& sc : scenes)
            if (name.rfind(sc.name + ".", 0) == 0) return sc.name;
        return {};
    };
    std::vector<std::string> names = {current + ".camera.zoom", current + ".camera.pos"};
    for (const std::string& name : demo_hud_tracks()) {
        const std::string owner = scene_of(name);
        if ((owner.empty() || owner == current) &&
            std::find(names.begin(), names.end(), name) == names.end())
            names.push_back(name);
    }
    const TrackSet& set = s.loaded.tracks;
    for (const std::string& name : names) {
        const int i = set.find(name);
        if (i < 0) continue;
        const Track& t = set.tracks[static_cast<std::size_t>(i)];
        const TrackValue v = sample(t, s.frame, s.mode);
        std::string line = name;
        for (int d = 0; d < t.dims; ++d) {
            // to_real gives turns for angle tracks; track files (and people) use degrees.
            const double real = to_real(t, v[static_cast<std::size_t>(d)]);
            line += ' ';
            line += fixed3(t.angle ? real * 360.0 : real);
        }
        if (t.angle) line += " deg";
        lines.push_back(line);
    }
    return lines;
}

void compose(const PlayerState& s, long long now_ms, Framebuffer& fb) {
    render_frame(*s.loaded.demo, s.frame, RenderOptions{s.mode, s.falcon}, fb);
    if (s.hud) draw_hud(s, fb);
    if (!s.messages.empty()) draw_messages(s, now_ms, fb);
}

} // namespace knot::cli
