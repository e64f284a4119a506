// The player without SDL: its clocks, the actions its keys map to, seeking,
// pausing, reloading the track file, its soundtrack, screenshots, on-screen
// messages that fade and the HUD. Pure apart from reading the track file and
// writing screenshots, so it is unit-tested headless; tools/player_sdl.cpp
// only turns SDL events into Actions, feeds the audio device and presents
// what compose() draws. The audio clock is in tools/audio_clock.hpp.
#pragma once

#include "effects/demo.hpp"
#include "engine/framebuffer.hpp"
#include "tools/player.hpp"
#include "tools/soundtrack.hpp"
#include "tools/track_source.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace knot::cli {

// What a key does. The SDL file maps keys to these; tests apply them directly.
enum class Action {
    quit,
    toggle_pause,
    back_second,
    forward_second,
    step_back,    // one frame, and pause
    step_forward, // one frame, and pause
    toggle_interp,
    toggle_falcon,
    toggle_hud,
    screenshot,
    reload,
    toggle_fullscreen, // the window's business: apply() only reports it
};

// Where the frame on screen comes from. The player asks its clock once per
// loop for the frame to show; a user's seek or pause is told to the clock so
// that an external one (an audio device, a Rocket editor) can follow it.
struct ClockSource {
    virtual ~ClockSource() = default;
    // The frame to show now, given the one on screen. `paused`: the user paused.
    virtual Frame tick(Frame current, bool paused, Frame frame_count) = 0;
    // The user moved to `frame` (a seek or a step), or paused / resumed.
    virtual void seeked(Frame frame) { (void)frame; }
    virtual void pause_changed(bool paused) { (void)paused; }
    // The soundtrack was re-made (a reload, L) while `frame` is on screen.
    virtual void sound_changed(Frame frame) { (void)frame; }
};

// The 50 Hz wall clock: counter ticks (`frequency` per second, read through
// `counter`, e.g. SDL_GetPerformanceCounter) become whole frames; after a
// stall (a dragged window) it catches up at most one second; at the end of the
// demo it wraps to frame 0.
struct WallClock final : ClockSource {
    WallClock(std::function<std::uint64_t()> counter, std::uint64_t frequency);
    Frame tick(Frame current, bool paused, Frame frame_count) override;
    void seeked(Frame frame) override;
    void pause_changed(bool paused) override;

    std::function<std::uint64_t()> counter;
    std::uint64_t frequency;
    std::uint64_t last = 0;
    std::uint64_t pending = 0; // ticks times 50 not yet turned into frames
};

// A frame supplied from outside (set `position` whenever it is known); the
// frame on screen stays put while it is empty. Seeks are remembered in
// `requested` for the owner to pass on.
struct ExternalClock final : ClockSource {
    Frame tick(Frame current, bool paused, Frame frame_count) override;
    void seeked(Frame frame) override { requested = frame; }

    std::optional<Frame> position;
    std::optional<Frame> requested;
};

// An on-screen line. It shows fully for `hold_ms`, then fades out over kFadeMs.
struct Message {
    std::string text;
    bool error = false;
    long long born_ms = 0;
    long long hold_ms = 0;
};
inline constexpr long long kNoteHoldMs = 2500;  // "linear", "saved ...", "reloaded ..."
inline constexpr long long kErrorHoldMs = 8000; // a failed reload: time to read it
inline constexpr long long kFadeMs = 1000;
inline constexpr int kMaxMessages = 5;       // lines on screen at once, newest last
inline constexpr int kReloadErrorsShown = 3; // a broken file: its first errors, then the count

// 256 while a message shows fully, falling to 0 over its fade; 0 once expired.
int message_alpha(const Message& m, long long now_ms);

struct PlayerState {
    PlayArgs args;
    Frame frame_count = 0;
    LoadedDemo loaded;
    long long mtime_ns = -1; // of args.tracks when last read
    long long last_watch_ms = 0;
    Frame frame = 0;
    EvalMode mode = EvalMode::spline;
    bool falcon = false;
    bool paused = false;
    bool hud = false;
    bool quit = false;
    bool dirty = true; // the picture changed since it was last presented
    std::vector<Message> messages;
    std::string shots_dir;              // where S saves: args.shots, or out/screenshots
    std::vector<std::string> hud_extra; // lines a follower adds (the Rocket connection and row)
    // The sound of the run (args.music, or the synth on the playing tracks in
    // `mode`); the synth is re-made on a reload and on L, and then
    // `sound_remade` tells advance() to tell the clock.
    std::unique_ptr<Soundtrack> sound;
    bool sound_remade = false;
};

// Loads the tracks (throwing TracksFailed, every error already on stderr).
PlayerState make_player_state(const PlayArgs& args);

// Applies one action at time now_ms. Returns true for toggle_fullscreen, which
// only the window can do.
bool apply(PlayerState& s, Action a, ClockSource& clock, long long now_ms);

// Advances the frame from the clock (first passing on a re-made soundtrack).
void advance(PlayerState& s, ClockSource& clock);

// Re-makes the synth from the playing demo and mode (after L, or tracks
// changed from outside, as a Rocket editor does). A music file depends on
// neither and stays. On failure an error is posted and the old sound stays.
void remake_sound(PlayerState& s, long long now_ms);

// Every quarter second, reloads the track file when its modification time changed.
void watch_tracks(PlayerState& s, long long now_ms);

// Reloads args.tracks: on success a note (and a line on stdout) and the
// synth re-made; on errors (the file's, or the synth's with the new tracks)
// the first kReloadErrorsShown and the count on screen (all on stderr), and
// the last good tracks keep playing.
void reload(PlayerState& s, long long now_ms);

// Renders the frame on screen into fb and writes it under shots_dir as
// knot_NNNNN.png, creating the folder; a note gives the full path.
void screenshot(PlayerState& s, Framebuffer& fb, long long now_ms);

// Adds a note or an error line; drops the oldest beyond kMaxMessages.
void post(PlayerState& s, std::string text, bool error, long long now_ms);

// Drops expired messages; true when one was dropped (the picture changes).
bool expire_messages(PlayerState& s, long long now_ms);

// True while a message is fading (the picture changes every frame).
bool messages_fading(const PlayerState& s, long long now_ms);

// The HUD's lines: frame, scene, the music's beat and row (and a module's
// order, then its tempo; nothing for a WAV or Ogg file), mode, and the
// on-screen scene's tracks with angles in degrees.
std::vector<std::string> hud_lines(const PlayerState& s);

// The picture: the frame, the HUD when on, the messages (faded).
void compose(const PlayerState& s, long long now_ms, Framebuffer& fb);

// What --frames counts: each demo frame shown once, and while paused (by the
// user or an editor) the frame on screen once a frame period, so a paused
// run still ends. Only a pause counts time: a playing demo whose clock holds
// a frame a little longer (a timer's jitter, an audio device's chunks) counts
// each of its frames once.
struct ShownFrames {
    long long count = 0;
    Frame last = -1; // the frame last presented, -1 before the first
    long long counted_at = 0;
    // After a loop turn: `on_screen` the frame presented last (-1: none yet).
    void update(Frame on_screen, bool paused, long long now_ms);
};

} // namespace knot::cli
