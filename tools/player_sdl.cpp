// `knot play`: the SDL2 window. The only file of knot that includes SDL, and
// a thin one: it opens the window, turns key presses into Actions, and
// presents the picture PlayerState composes (tools/player_state.hpp holds the
// clock, seeking, reloading and messages). The frame comes from a 50 Hz
// WallClock on SDL_GetPerformanceCounter, whatever the display's rate.
#include "tools/player.hpp"
#include "tools/player_state.hpp"
#include "tools/rocket_player.hpp"
#include "tools/rocket_socket.hpp"

#include <SDL.h>

#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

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

std::optional<Action> action_for(SDL_Keycode key) {
    switch (key) {
    case SDLK_ESCAPE: return Action::quit;
    case SDLK_SPACE: return Action::toggle_pause;
    case SDLK_LEFT: return Action::back_second;
    case SDLK_RIGHT: return Action::forward_second;
    case SDLK_COMMA: return Action::step_back;
    case SDLK_PERIOD: return Action::step_forward;
    case SDLK_l: return Action::toggle_interp;
    case SDLK_f: return Action::toggle_falcon;
    case SDLK_h: return Action::toggle_hud;
    case SDLK_s: return Action::screenshot;
    case SDLK_r: return Action::reload;
    case SDLK_F11: return Action::toggle_fullscreen;
    default: return std::nullopt;
    }
}

struct Window {
    // Declared first: SDL_Quit runs after the window, renderer and texture are gone.
    SdlSession sdl;
    std::unique_ptr<SDL_Window, SdlDeleter> window;
    std::unique_ptr<SDL_Renderer, SdlDeleter> renderer;
    std::unique_ptr<SDL_Texture, SdlDeleter> texture;

    explicit Window(int scale) {
        window.reset(SDL_CreateWindow("knot", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, kScreenW * scale,
                                      kScreenH * scale, SDL_WINDOW_RESIZABLE));
        if (!window)
            throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError() +
                                     "; without a display, `knot render` writes the frames to PNG");
        renderer.reset(SDL_CreateRenderer(window.get(), -1, SDL_RENDERER_PRESENTVSYNC));
        if (!renderer) renderer.reset(SDL_CreateRenderer(window.get(), -1, 0));
        if (!renderer) throw std::runtime_error(std::string("cannot create an SDL renderer: ") + SDL_GetError());
        // Letterboxed integer scaling of the 320x200 picture at any window size.
        SDL_RenderSetLogicalSize(renderer.get(), kScreenW, kScreenH);
        SDL_RenderSetIntegerScale(renderer.get(), SDL_TRUE);
        texture.reset(SDL_CreateTexture(renderer.get(), SDL_PIXELFORMAT_RGB888, SDL_TEXTUREACCESS_STREAMING,
                                        kScreenW, kScreenH));
        if (!texture) throw std::runtime_error(std::string("cannot create an SDL texture: ") + SDL_GetError());
    }

    void toggle_fullscreen() {
        const bool full = (SDL_GetWindowFlags(window.get()) & SDL_WINDOW_FULLSCREEN_DESKTOP) != 0;
        SDL_SetWindowFullscreen(window.get(), full ? 0 : SDL_WINDOW_FULLSCREEN_DESKTOP);
    }

    void present(const Framebuffer& fb) {
        SDL_UpdateTexture(texture.get(), nullptr, fb.color.data(), kScreenW * static_cast<int>(sizeof(Pixel)));
        SDL_SetRenderDrawColor(renderer.get(), 0, 0, 0, 255);
        SDL_RenderClear(renderer.get());
        SDL_RenderCopy(renderer.get(), texture.get(), nullptr, nullptr);
        SDL_RenderPresent(renderer.get());
    }
};

long long now_ms() { return static_cast<long long>(SDL_GetTicks64()); }

} // namespace

int run_player(const PlayArgs& args) {
    // The tracks are loaded (and every error printed) before any window opens.
    PlayerState state = make_player_state(args);
    Window win(args.scale);
    WallClock clock(SDL_GetPerformanceCounter, SDL_GetPerformanceFrequency());
    std::unique_ptr<RocketSession> rocket;
    if (!args.rocket.empty()) {
        RocketAddress address;
        std::string why;
        if (!parse_rocket_address(args.rocket, address, why)) throw std::runtime_error("--rocket: " + why);
        rocket = std::make_unique<RocketSession>(state, address, make_tcp_transport(address));
        state.hud = true; // the connection state and row are on the HUD
    }
    auto fb = std::make_unique<Framebuffer>();
    long long shown = 0;
    while (!state.quit) {
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            if (e.type == SDL_QUIT) state.quit = true;
            if (e.type == SDL_WINDOWEVENT) state.dirty = true;
            if (e.type != SDL_KEYDOWN) continue;
            if (const std::optional<Action> a = action_for(e.key.keysym.sym))
                if (apply(state, *a, clock, now_ms())) win.toggle_fullscreen();
        }
        if (state.quit) break;
        advance(state, clock);
        const long long now = now_ms();
        if (rocket) rocket_update(state, *rocket, clock, now);
        watch_tracks(state, now);
        expire_messages(state, now);
        if (state.dirty || messages_fading(state, now)) {
            compose(state, now, *fb);
            win.present(*fb);
            state.dirty = false;
            if (args.frames > 0 && ++shown >= args.frames) break;
        } else {
            SDL_Delay(1);
        }
    }
    return 0;
}

} // namespace knot::cli
