// The audio clock and the choice of the player's clock (see audio_clock.hpp).
#include "tools/audio_clock.hpp"

#include "engine/synth.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace knot::cli {

AudioClock::AudioClock(AudioDevice& device, RenderAudio render, Frame start)
    : device_(device), render_(std::move(render)), start_(start), start_played_(device.played()) {
    device_.pause(true); // until the first tick has queued the start
}

void AudioClock::restart(Frame frame) {
    device_.clear();
    start_ = frame;
    start_played_ = device_.played();
    queued_ = 0;
}

void AudioClock::pause_changed(bool paused) {
    // Resuming waits for the next tick, which queues before it unpauses.
    if (paused && !device_paused_) {
        device_.pause(true);
        device_paused_ = true;
    }
}

Frame AudioClock::tick(Frame current, bool paused, Frame frame_count) {
    if (paused) {
        pause_changed(true);
        return current;
    }
    const std::uint64_t played = device_.played();
    const std::uint64_t since = played > start_played_ ? played - start_played_ : 0;
    const std::int64_t playing =
        std::min(static_cast<std::int64_t>(since / synth::kSamplesPerFrame), queued_);
    const auto frame_at = [&](std::int64_t i) {
        return static_cast<Frame>((start_ + i) % frame_count);
    };
    std::array<std::int16_t, synth::kFrameValues> pcm{};
    while (queued_ <= playing + kAudioFramesAhead) {
        render_(frame_at(queued_), pcm.data());
        device_.queue(pcm.data(), pcm.size());
        ++queued_;
    }
    if (device_paused_) {
        device_.pause(false);
        device_paused_ = false;
    }
    return frame_at(playing);
}

std::unique_ptr<ClockSource> player_clock(PlayerState& s, AudioDevice* device,
                                          const std::string& why,
                                          std::function<std::uint64_t()> counter,
                                          std::uint64_t frequency, long long now_ms) {
    if (device) {
        RenderAudio render = [&s](Frame k, std::int16_t* out) { s.sound->render_frame(k, out); };
        return std::make_unique<AudioClock>(*device, std::move(render), s.frame);
    }
    const std::string text = "no audio device (" + why + "): playing silently at 50 Hz";
    post(s, text, false, now_ms);
    std::fprintf(stderr, "knot play: %s\n", text.c_str());
    return std::make_unique<WallClock>(std::move(counter), frequency);
}

} // namespace knot::cli
