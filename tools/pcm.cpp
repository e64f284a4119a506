// Channels and rate of decoded sound to the soundtrack's 48000 Hz stereo.
#include "tools/pcm.hpp"

#include <algorithm>
#include <stdexcept>

namespace knot::cli {

namespace {

// floor(num / den + 1/2) for den > 0, num of either sign.
std::int64_t round_div(std::int64_t num, std::int64_t den) {
    const std::int64_t twice = 2 * num + den; // floor((2 num + den) / (2 den))
    const std::int64_t q = twice / (2 * den);
    return (twice % (2 * den) < 0) ? q - 1 : q;
}

} // namespace

Resampler::Resampler(int rate, int channels, std::int64_t max_frames)
    : rate_(rate), channels_(channels), max_frames_(std::max<std::int64_t>(max_frames, 0)) {
    if (rate <= 0 || channels <= 0) throw std::logic_error("Resampler: no rate or channels");
}

void Resampler::expect(std::int64_t source_frames) {
    // source_frames < 2^32 (a WAV's or Ogg's count), so source_frames * 48000 fits.
    const std::int64_t frames = std::clamp<std::int64_t>(source_frames, 0, 1LL << 32);
    out_.reserve(static_cast<std::size_t>(2 * std::min(max_frames_, frames * kMusicRate / rate_)));
}

bool Resampler::full() const {
    return static_cast<std::int64_t>(out_.size()) / 2 >= max_frames_;
}

void Resampler::push(const std::int16_t* samples, std::int64_t frames) {
    for (std::int64_t n = 0; n < frames && !full(); ++n) {
        const std::int16_t* f = samples + n * channels_;
        window_.push_back(f[0]);
        window_.push_back(f[channels_ == 1 ? 0 : 1]); // mono on both sides
        ++received_;
        // Output frame i needs source frames floor(i * rate / 48000) and the next.
        if (window_.size() >= 4096) emit(false);
    }
}

// Makes every output frame whose two source frames are here (last: the
// source is over, and its last frame stands for the one after it).
void Resampler::emit(bool last) {
    for (;;) {
        const std::int64_t i = static_cast<std::int64_t>(out_.size()) / 2;
        if (i >= max_frames_) break;
        // i < 2^31 and rates < 2^31, so i * rate fits.
        const std::int64_t p = i * rate_; // the source position times 48000
        const std::int64_t n = p / kMusicRate, f = p % kMusicRate;
        // Output frames: floor(source frames * 48000 / rate), so the source
        // must reach (i + 1) * rate / 48000 (and frame n + 1 be here, unless last).
        if ((i + 1) * rate_ > received_ * kMusicRate || (!last && n + 1 >= received_)) break;
        const std::int64_t next = std::min(n + 1, received_ - 1);
        for (int s = 0; s < 2; ++s) {
            const std::int64_t a = window_[static_cast<std::size_t>(2 * (n - window_start_) + s)];
            const std::int64_t b =
                window_[static_cast<std::size_t>(2 * (next - window_start_) + s)];
            const std::int64_t v = f == 0 ? a * kMusicRate : a * (kMusicRate - f) + b * f;
            out_.push_back(static_cast<std::int16_t>(round_div(v, kMusicRate)));
        }
    }
    // Source frames before the next output frame's first are not needed again.
    const std::int64_t keep =
        std::min(received_, static_cast<std::int64_t>(out_.size()) / 2 * rate_ / kMusicRate);
    if (keep > window_start_) {
        window_.erase(window_.begin(), window_.begin() + 2 * (keep - window_start_));
        window_start_ = keep;
    }
}

std::vector<std::int16_t> Resampler::finish() {
    emit(true);
    return std::move(out_);
}

std::vector<std::int16_t> to_soundtrack_pcm(const Pcm& in, std::int64_t max_frames) {
    if (in.rate <= 0 || in.channels <= 0)
        throw std::logic_error("to_soundtrack_pcm: no rate or channels");
    Resampler r(in.rate, in.channels, max_frames);
    r.push(in.samples.data(), static_cast<std::int64_t>(in.samples.size()) / in.channels);
    return r.finish();
}

} // namespace knot::cli
