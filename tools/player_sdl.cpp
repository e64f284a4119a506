// `knot play`: the SDL2 window and audio device. The only file of knot that
// includes SDL, and a thin one: it opens the window and the device, turns key
// presses into Actions, presents the picture PlayerState composes and hands
// the device the samples the AudioClock queues (tools/player_state.hpp holds
// seeking, reloading and messages, tools/audio_clock.hpp the clock). The frame
// is the one the device is playing, whatever the display's rate; with no audio
// device it comes from a 50 Hz WallClock on SDL_GetPerformanceCounter.
#include "engine/synth.hpp"
#include "tools/audio_clock.hpp"
#include "tools/interrupt.hpp"
#include "tools/player.hpp"
#include "tools/player_state.hpp"
#include "tools/rocket_player.hpp"
#include "tools/rocket_socket.hpp"

#include <SDL.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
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
        const char* x11 = std::getenv("DISPLAY");
        const char* wayland = std::getenv("WAYLAND_DISPLAY");
        if (!asked && x11 == nullptr && wayland == nullptr) throw std::runtime_error(kNoDisplay);
        // Only DISPLAY: X11 alone, so that SDL's Wayland probe prints nothing.
        if (!asked && wayland == nullptr) SDL_SetHint(SDL_HINT_VIDEODRIVER, "x11");
        const std::string on = asked     ? ""
                               : wayland ? std::string(" on WAYLAND_DISPLAY=") + wayland
                                         : std::string(" on DISPLAY=") + x11;
        // Ctrl-C and kill become SDL's quit event, as a window's close button.
        cli::restore_default_action(SIGINT);
        cli::restore_default_action(SIGTERM);
        if (SDL_Init(SDL_INIT_VIDEO) != 0)
            throw std::runtime_error("cannot open a window" + on + " (" + SDL_GetError() +
                                     "); without a display, `knot render` writes the frames to "
                                     "PNG");
        // With no display SDL quietly falls back to its offscreen driver and
        // would "play" into nothing; only a user who asks for such a driver
        // (SDL_VIDEODRIVER=dummy, as the smoke test does) gets one.
        const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
        if ((driver == "offscreen" || driver == "dummy") && !asked) {
            SDL_Quit();
            throw std::runtime_error("cannot open a window" + on +
                                     " (no display there); without a display, `knot render` "
                                     "writes the frames to PNG");
        }
    }
    ~SdlSession() { SDL_Quit(); }
    SdlSession(const SdlSession&) = delete;
    SdlSession& operator=(const SdlSession&) = delete;
};

std::optional<Action> action_for(SDL_Keycode key) {
    switch (key) {
    case SDLK_ESCAPE:
        return Action::quit;
    case SDLK_SPACE:
        return Action::toggle_pause;
    case SDLK_LEFT:
        return Action::back_second;
    case SDLK_RIGHT:
        return Action::forward_second;
    case SDLK_COMMA:
        return Action::step_back;
    case SDLK_PERIOD:
        return Action::step_forward;
    case SDLK_l:
        return Action::toggle_interp;
    case SDLK_f:
        return Action::toggle_falcon;
    case SDLK_h:
        return Action::toggle_hud;
    case SDLK_s:
        return Action::screenshot;
    case SDLK_r:
        return Action::reload;
    case SDLK_F11:
        return Action::toggle_fullscreen;
    default:
        return std::nullopt;
    }
}

struct Window {
    // Declared first: SDL_Quit runs after the window, renderer and texture are gone.
    SdlSession sdl;
    std::unique_ptr<SDL_Window, SdlDeleter> window;
    std::unique_ptr<SDL_Renderer, SdlDeleter> renderer;
    std::unique_ptr<SDL_Texture, SdlDeleter> texture;

    explicit Window(int scale) {
        window.reset(SDL_CreateWindow("knot", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                      kScreenW * scale, kScreenH * scale, SDL_WINDOW_RESIZABLE));
        if (!window)
            throw std::runtime_error(std::string("cannot open a window: ") + SDL_GetError() +
                                     "; without a display, `knot render` writes the frames to PNG");
        renderer.reset(SDL_CreateRenderer(window.get(), -1, SDL_RENDERER_PRESENTVSYNC));
        if (!renderer) renderer.reset(SDL_CreateRenderer(window.get(), -1, 0));
        if (!renderer)
            throw std::runtime_error(std::string("cannot create an SDL renderer: ") +
                                     SDL_GetError());
        // Letterboxed integer scaling of the 320x200 picture at any window size.
        SDL_RenderSetLogicalSize(renderer.get(), kScreenW, kScreenH);
        SDL_RenderSetIntegerScale(renderer.get(), SDL_TRUE);
        texture.reset(SDL_CreateTexture(renderer.get(), SDL_PIXELFORMAT_RGB888,
                                        SDL_TEXTUREACCESS_STREAMING, kScreenW, kScreenH));
        if (!texture)
            throw std::runtime_error(std::string("cannot create an SDL texture: ") +
                                     SDL_GetError());
    }

    void toggle_fullscreen() {
        const bool full = (SDL_GetWindowFlags(window.get()) & SDL_WINDOW_FULLSCREEN_DESKTOP) != 0;
        SDL_SetWindowFullscreen(window.get(), full ? 0 : SDL_WINDOW_FULLSCREEN_DESKTOP);
    }

    void present(const Framebuffer& fb) {
        SDL_UpdateTexture(texture.get(), nullptr, fb.color.data(),
                          kScreenW * static_cast<int>(sizeof(Pixel)));
        SDL_SetRenderDrawColor(renderer.get(), 0, 0, 0, 255);
        SDL_RenderClear(renderer.get());
        SDL_RenderCopy(renderer.get(), texture.get(), nullptr, nullptr);
        SDL_RenderPresent(renderer.get());
    }
};

// Sends stderr to /dev/null while it lives: alsa-lib prints a screenful when
// there is no sound card, and SDL_GetError already says what failed.
struct QuietStderr {
    int saved = ::dup(2);
    QuietStderr() {
        std::fflush(stderr);
        const int null = ::open("/dev/null", O_WRONLY);
        if (null >= 0) {
            ::dup2(null, 2);
            ::close(null);
        }
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (saved >= 0) {
            ::dup2(saved, 2);
            ::close(saved);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;
};

// SDL's audio device as the AudioClock's: 48000 Hz, signed 16-bit stereo,
// fed with SDL_QueueAudio from the main loop, so the synth runs on one thread.
class SdlAudio final : public AudioDevice {
  public:
    // A device, or null with `why` saying why there is none. SDL's dummy
    // driver plays into nothing at no rate of its own: it counts as none.
    static std::unique_ptr<SdlAudio> open(std::string& why) {
        const QuietStderr quiet;
        if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
            why = SDL_GetError();
            return nullptr;
        }
        const std::string driver = SDL_GetCurrentAudioDriver() ? SDL_GetCurrentAudioDriver() : "";
        if (driver == "dummy") {
            SDL_QuitSubSystem(SDL_INIT_AUDIO);
            why = "SDL audio driver 'dummy'";
            return nullptr;
        }
        SDL_AudioSpec want{};
        want.freq = synth::kSampleRate;
        want.format = AUDIO_S16SYS;
        want.channels = 2;
        want.samples = 512; // the device takes 10.7 ms at a time: the frame advances that evenly
        SDL_AudioSpec have{};
        const SDL_AudioDeviceID id = SDL_OpenAudioDevice(nullptr, 0, &want, &have, 0);
        if (id == 0) {
            why = SDL_GetError();
            SDL_QuitSubSystem(SDL_INIT_AUDIO);
            return nullptr;
        }
        return std::unique_ptr<SdlAudio>(new SdlAudio(id));
    }
    ~SdlAudio() override {
        SDL_CloseAudioDevice(id_);
        SDL_QuitSubSystem(SDL_INIT_AUDIO);
    }
    SdlAudio(const SdlAudio&) = delete;
    SdlAudio& operator=(const SdlAudio&) = delete;

    std::uint64_t played() override {
        return queued_ - SDL_GetQueuedAudioSize(id_) / kBytesPerSample;
    }
    void queue(const std::int16_t* values, std::size_t count) override {
        const std::size_t bytes = count * sizeof(std::int16_t);
        if (SDL_QueueAudio(id_, values, static_cast<Uint32>(bytes)) == 0)
            queued_ += bytes / kBytesPerSample;
    }
    void clear() override {
        // Locked, so the device takes nothing between the count and the clear.
        SDL_LockAudioDevice(id_);
        queued_ -= SDL_GetQueuedAudioSize(id_) / kBytesPerSample;
        SDL_ClearQueuedAudio(id_);
        SDL_UnlockAudioDevice(id_);
    }
    void pause(bool paused) override { SDL_PauseAudioDevice(id_, paused ? 1 : 0); }

  private:
    static constexpr std::uint64_t kBytesPerSample = 2 * sizeof(std::int16_t); // one stereo sample
    explicit SdlAudio(SDL_AudioDeviceID id) : id_(id) {}
    SDL_AudioDeviceID id_;
    std::uint64_t queued_ = 0; // stereo samples queued since the device opened, less those cleared
};

long long now_ms() {
    return static_cast<long long>(SDL_GetTicks64());
}

} // namespace

int run_player(const PlayArgs& args) {
    // The tracks are loaded (and every error printed) before any window opens.
    PlayerState state = make_player_state(args);
    Window win(args.scale);
    std::string no_audio;
    const std::unique_ptr<SdlAudio> audio = SdlAudio::open(no_audio);
    const std::unique_ptr<ClockSource> clock_ptr =
        player_clock(state, audio.get(), no_audio, SDL_GetPerformanceCounter,
                     SDL_GetPerformanceFrequency(), now_ms());
    ClockSource& clock = *clock_ptr;
    std::unique_ptr<RocketSession> rocket;
    if (!args.rocket.empty()) {
        RocketAddress address;
        std::string why;
        if (!parse_rocket_address(args.rocket, address, why))
            throw std::runtime_error("--rocket: " + why);
        rocket = std::make_unique<RocketSession>(state, address, make_tcp_transport(address));
        state.hud = true; // the connection state and row are on the HUD
    }
    auto fb = std::make_unique<Framebuffer>();
    ShownFrames shown; // for --frames
    Frame on_screen = -1;
    long long faded_at = 0;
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
        // A fading note redraws at most every 16 ms: without vsync (a dummy
        // or virtual display) it would redraw as fast as the loop turns.
        const bool fade = messages_fading(state, now) && now - faded_at >= 16;
        if (state.dirty || fade) {
            compose(state, now, *fb);
            win.present(*fb);
            state.dirty = false;
            if (fade) faded_at = now;
            on_screen = state.frame;
        } else {
            SDL_Delay(1);
        }
        shown.update(on_screen, state.paused, now);
        if (args.frames > 0 && shown.count >= args.frames) break;
    }
    return 0;
}

} // namespace knot::cli
