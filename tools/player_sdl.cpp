// `knot play`: the SDL2 window. The only file of knot that includes SDL.
// The timeline is a frame counter stepped in whole frames at 50 Hz from
// SDL_GetPerformanceCounter, whatever the display's rate; the picture shown is
// render_frame(counter), so pausing, seeking and reloading never disturb it.
#include "effects/demo.hpp"
#include "engine/draw2d.hpp"
#include "engine/font8x8.hpp"
#include "engine/png.hpp"
#include "tools/player.hpp"
#include "tools/track_source.hpp"

#include <SDL.h>

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <cstdlib>
#include <string>
#include <vector>

namespace knot::cli {

namespace {

struct SdlDeleter {
    void operator()(SDL_Window* w) const { SDL_DestroyWindow(w); }
    void operator()(SDL_Renderer* r) const { SDL_DestroyRenderer(r); }
    void operator()(SDL_Texture* t) const { SDL_DestroyTexture(t); }
};

const char* const kNoDisplay = "no display to open a window on (DISPLAY and WAYLAND_DISPLAY are "
                               "unset); `knot render` writes the frames to PNG instead";

struct SdlSession {
    SdlSession() {
        // No X11 or Wayland display and no driver asked for: say so before SDL
        // probes (its Wayland probe prints noise of its own). A console user
        // can still ask for a driver, e.g. SDL_VIDEODRIVER=kmsdrm.
        const bool asked = std::getenv("SDL_VIDEODRIVER") != nullptr;
        if (!asked && std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr)
            throw std::runtime_error(kNoDisplay);
        if (SDL_Init(SDL_INIT_VIDEO) != 0)
            throw std::runtime_error(std::string("cannot open a window (") + SDL_GetError() +
                                     "); without a display, `knot render` writes the frames to PNG");
        // With no display SDL quietly falls back to its offscreen driver and
        // would "play" into nothing; only a user who asks for such a driver
        // (SDL_VIDEODRIVER=dummy, as the smoke test does) gets one.
        const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
        if ((driver == "offscreen" || driver == "dummy") && !asked) {
            SDL_Quit();
            throw std::runtime_error(kNoDisplay);
        }
    }
    ~SdlSession() { SDL_Quit(); }
    SdlSession(const SdlSession&) = delete;
    SdlSession& operator=(const SdlSession&) = delete;
};

// The file's modification time, or -1 when it cannot be read.
long long mtime_ns(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return -1;
    return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

std::string fixed3(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return buf;
}

// Lines of at most `width` characters.
std::vector<std::string> wrap(const std::string& s, std::size_t width, std::size_t max_lines) {
    std::vector<std::string> lines;
    for (std::size_t i = 0; i < s.size() && lines.size() < max_lines; i += width) lines.push_back(s.substr(i, width));
    return lines;
}

class Player {
  public:
    explicit Player(const PlayArgs& args) : args_(args), frame_count_(demo_frame_count()) {
        mode_ = args.interp == "linear" ? EvalMode::linear : EvalMode::spline;
        falcon_ = args.falcon;
        loaded_ = load_demo_or_fail(args.tracks);
        if (!args.tracks.empty()) mtime_ = mtime_ns(args.tracks);
    }

    int run() {
        sdl_.emplace();
        window_.reset(SDL_CreateWindow("knot", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, kScreenW * args_.scale,
                                       kScreenH * args_.scale, SDL_WINDOW_RESIZABLE));
        if (!window_) throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError() +
                                               "; without a display, `knot render` writes the frames to PNG");
        renderer_.reset(SDL_CreateRenderer(window_.get(), -1, SDL_RENDERER_PRESENTVSYNC));
        if (!renderer_) renderer_.reset(SDL_CreateRenderer(window_.get(), -1, 0));
        if (!renderer_) throw std::runtime_error(std::string("cannot create an SDL renderer: ") + SDL_GetError());
        // Letterboxed integer scaling of the 320x200 picture at any window size.
        SDL_RenderSetLogicalSize(renderer_.get(), kScreenW, kScreenH);
        SDL_RenderSetIntegerScale(renderer_.get(), SDL_TRUE);
        texture_.reset(SDL_CreateTexture(renderer_.get(), SDL_PIXELFORMAT_RGB888, SDL_TEXTUREACCESS_STREAMING,
                                         kScreenW, kScreenH));
        if (!texture_) throw std::runtime_error(std::string("cannot create an SDL texture: ") + SDL_GetError());

        const Uint64 freq = SDL_GetPerformanceFrequency();
        Uint64 last = SDL_GetPerformanceCounter();
        Uint64 acc = 0; // counter ticks times 50 not yet turned into frames
        Uint64 last_watch = last;
        bool dirty = true;
        long long shown = 0;
        while (!quit_) {
            SDL_Event e;
            while (SDL_PollEvent(&e)) dirty |= handle(e);
            const Uint64 now = SDL_GetPerformanceCounter();
            if (!paused_) {
                acc += (now - last) * kFramesPerSecond;
                // After a stall (a dragged window) catch up at most one second.
                if (acc > freq * kFramesPerSecond) acc = freq * kFramesPerSecond;
                while (acc >= freq) {
                    acc -= freq;
                    frame_ = frame_ + 1 < frame_count_ ? frame_ + 1 : 0;
                    dirty = true;
                }
            }
            last = now;
            if (!args_.tracks.empty() && now - last_watch > freq / 4) {
                last_watch = now;
                const long long m = mtime_ns(args_.tracks);
                if (m != mtime_) {
                    mtime_ = m;
                    reload();
                    dirty = true;
                }
            }
            if (dirty) {
                present();
                dirty = false;
                if (args_.frames > 0 && ++shown >= args_.frames) break;
            } else {
                SDL_Delay(1);
            }
        }
        return 0;
    }

  private:
    bool handle(const SDL_Event& e) {
        if (e.type == SDL_QUIT) {
            quit_ = true;
            return false;
        }
        if (e.type == SDL_WINDOWEVENT) return true;
        if (e.type != SDL_KEYDOWN) return false;
        switch (e.key.keysym.sym) {
        case SDLK_ESCAPE: quit_ = true; return false;
        case SDLK_SPACE: paused_ = !paused_; return true;
        case SDLK_LEFT: seek(-kFramesPerSecond); return true;
        case SDLK_RIGHT: seek(kFramesPerSecond); return true;
        case SDLK_COMMA: paused_ = true; seek(-1); return true;
        case SDLK_PERIOD: paused_ = true; seek(1); return true;
        case SDLK_l: mode_ = mode_ == EvalMode::spline ? EvalMode::linear : EvalMode::spline; return true;
        case SDLK_f: falcon_ = !falcon_; return true;
        case SDLK_h: hud_ = !hud_; return true;
        case SDLK_s: screenshot(); return true;
        case SDLK_r: reload(); return true;
        case SDLK_F11: {
            const bool full = (SDL_GetWindowFlags(window_.get()) & SDL_WINDOW_FULLSCREEN_DESKTOP) != 0;
            SDL_SetWindowFullscreen(window_.get(), full ? 0 : SDL_WINDOW_FULLSCREEN_DESKTOP);
            return true;
        }
        default: return false;
        }
    }

    void seek(Frame delta) {
        const Frame f = frame_ + delta;
        frame_ = f < 0 ? 0 : f >= frame_count_ ? frame_count_ - 1 : f;
    }

    void reload() {
        if (args_.tracks.empty()) {
            message_ = "R: no --tracks file to reload (the built-in tracks are playing)";
            return;
        }
        LoadOutcome out = load_demo(args_.tracks);
        if (out.loaded) {
            loaded_ = std::move(*out.loaded);
            message_.clear();
            std::printf("knot play: reloaded %s\n", args_.tracks.c_str());
        } else {
            // Keep the last good tracks; show the first error on screen.
            message_ = out.errors.front();
            std::fprintf(stderr, "%s\n", message_.c_str());
        }
        std::fflush(stdout);
    }

    void screenshot() {
        char name[32];
        std::snprintf(name, sizeof name, "knot_%05d.png", static_cast<int>(frame_));
        render_frame(*loaded_.demo, frame_, RenderOptions{mode_, falcon_}, fb_);
        try {
            write_png(name, fb_);
            message_ = std::string("saved ") + name;
            std::printf("knot play: saved %s\n", name);
            std::fflush(stdout);
        } catch (const std::exception& ex) {
            message_ = ex.what();
        }
    }

    void draw_hud() {
        std::vector<std::string> lines;
        const std::vector<SceneInfo>& scenes = demo_scenes();
        const int scene = scene_at(frame_);
        lines.push_back("frame " + std::to_string(frame_) + "/" + std::to_string(frame_count_ - 1) +
                        (paused_ ? " paused" : ""));
        lines.push_back("scene " + (scene >= 0 && scene < static_cast<int>(scenes.size())
                                        ? scenes[static_cast<std::size_t>(scene)].name
                                        : std::string("?")));
        lines.push_back(std::string(mode_ == EvalMode::spline ? "spline" : "linear") + (falcon_ ? " falcon" : ""));
        const TrackSet& set = *loaded_.tracks;
        // The demo-wide HUD tracks, and those of the scene on screen: its
        // camera first, then the rest of its main tracks.
        const std::string current = scene >= 0 && scene < static_cast<int>(scenes.size())
                                        ? scenes[static_cast<std::size_t>(scene)].name
                                        : std::string();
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
        for (const std::string& name : names) {
            const int i = set.find(name);
            if (i < 0) continue;
            const Track& t = set.tracks[static_cast<std::size_t>(i)];
            const TrackValue v = sample(t, frame_, mode_);
            std::string line = name;
            for (int d = 0; d < t.dims; ++d) {
                line += ' ';
                line += fixed3(to_real(t, v[static_cast<std::size_t>(d)]));
            }
            lines.push_back(line);
        }
        int w = 0;
        for (const auto& l : lines) w = std::max(w, text_width(l));
        fill_rect(fb_, 0, 0, w + 4, static_cast<int>(lines.size()) * 9 + 3, rgb(0, 0, 0));
        for (std::size_t i = 0; i < lines.size(); ++i)
            draw_text(fb_, 2, 2 + static_cast<int>(i) * 9, lines[i], rgb(255, 255, 160));
    }

    void draw_message() {
        const std::vector<std::string> lines = wrap(message_, kScreenW / kGlyphSize, 5);
        const int h = static_cast<int>(lines.size()) * 9 + 3;
        fill_rect(fb_, 0, kScreenH - h, kScreenW, h, rgb(60, 0, 0));
        for (std::size_t i = 0; i < lines.size(); ++i)
            draw_text(fb_, 0, kScreenH - h + 2 + static_cast<int>(i) * 9, lines[i], rgb(255, 200, 200));
    }

    void present() {
        render_frame(*loaded_.demo, frame_, RenderOptions{mode_, falcon_}, fb_);
        if (hud_) draw_hud();
        if (!message_.empty()) draw_message();
        SDL_UpdateTexture(texture_.get(), nullptr, fb_.color.data(), kScreenW * static_cast<int>(sizeof(Pixel)));
        SDL_SetRenderDrawColor(renderer_.get(), 0, 0, 0, 255);
        SDL_RenderClear(renderer_.get());
        SDL_RenderCopy(renderer_.get(), texture_.get(), nullptr, nullptr);
        SDL_RenderPresent(renderer_.get());
    }

    PlayArgs args_;
    Frame frame_count_;
    LoadedDemo loaded_;
    long long mtime_ = -1;
    Frame frame_ = 0;
    EvalMode mode_ = EvalMode::spline;
    bool falcon_ = false;
    bool paused_ = false;
    bool hud_ = false;
    bool quit_ = false;
    std::string message_;
    Framebuffer fb_;
    // Declared before the window, renderer and texture: SDL_Quit runs after they are gone.
    std::optional<SdlSession> sdl_;
    std::unique_ptr<SDL_Window, SdlDeleter> window_;
    std::unique_ptr<SDL_Renderer, SdlDeleter> renderer_;
    std::unique_ptr<SDL_Texture, SdlDeleter> texture_;
};

} // namespace

int run_player(const PlayArgs& args) {
    // The tracks are loaded (and every error printed) before any window opens.
    auto player = std::make_unique<Player>(args);
    return player->run();
}

} // namespace knot::cli
