// The player's audio clock, without SDL: the frame on screen is the frame
// whose samples the audio device is playing, so picture and sound cannot
// drift. The device is an interface (tools/player_sdl.cpp has SDL's queue, the
// tests a fake one), and player_clock() picks this clock or, with no device,
// the 50 Hz wall clock and says so once.
#pragma once

#include "tools/player_state.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace knot::cli {

// A 48000 Hz stereo int16 output fed from a queue.
struct AudioDevice {
    virtual ~AudioDevice() = default;
    // Stereo samples the device has taken from the queue since it opened. It
    // only grows, and never past what was queued (a dry queue stops it).
    virtual std::uint64_t played() = 0;
    // Appends `count` interleaved L R values to the queue.
    virtual void queue(const std::int16_t* values, std::size_t count) = 0;
    // Drops what is queued and not yet played.
    virtual void clear() = 0;
    virtual void pause(bool paused) = 0;
};

// Frames queued beyond the one playing: 100 ms, so a stalled loop (a slow
// frame, a dragged window) does not run the device dry. Seeks clear the queue,
// so its length adds nothing to how fast a seek is heard.
inline constexpr int kAudioFramesAhead = 5;

// Frame k's synth::kFrameValues samples into out (the player's soundtrack).
using RenderAudio = std::function<void(Frame k, std::int16_t* out)>;

// Playback (re)starts at a frame: from then on the frame shown is that frame
// plus the device's samples played since, over 960, wrapping to 0 at the end
// of the demo like the wall clock. A seek or a step clears the queue and
// restarts at the new frame; a pause pauses the device (the picture holds, and
// nothing is queued until it resumes, at the same sample); a new soundtrack (a
// reload, L) restarts at the frame on screen so the new sound is heard at once.
struct AudioClock final : ClockSource {
    // The device may be paused or playing; playback starts at `start` on the
    // first tick that is not paused.
    AudioClock(AudioDevice& device, RenderAudio render, Frame start);
    Frame tick(Frame current, bool paused, Frame frame_count) override;
    void seeked(Frame frame) override { restart(frame); }
    void pause_changed(bool paused) override;
    void sound_changed(Frame frame) override { restart(frame); }

  private:
    void restart(Frame frame);

    AudioDevice& device_;
    RenderAudio render_;
    Frame start_;                // the frame playback (re)started at
    std::uint64_t start_played_; // device_.played() then
    std::int64_t queued_ = 0;    // frames queued since, in order from start_
    bool device_paused_ = true;  // as far as this clock knows; the first tick settles it
};

// The clock of `knot play`: the audio device's when one opened (`device`
// not null; it must outlive the clock), rendering s.sound; otherwise the 50 Hz
// wall clock on `counter`/`frequency`, with one message on screen and on
// stderr: "no audio device (WHY): playing silently at 50 Hz".
std::unique_ptr<ClockSource> player_clock(PlayerState& s, AudioDevice* device,
                                          const std::string& why,
                                          std::function<std::uint64_t()> counter,
                                          std::uint64_t frequency, long long now_ms);

} // namespace knot::cli
