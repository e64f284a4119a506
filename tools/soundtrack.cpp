// The demo's synth as a Soundtrack, or a music file (tools/music_file.cpp).
#include "tools/soundtrack.hpp"

#include "effects/demo_music.hpp"
#include "tools/music_file.hpp"

namespace knot::cli {

namespace {

class SynthSoundtrack final : public Soundtrack {
  public:
    SynthSoundtrack(const Demo& demo, EvalMode mode) : renderer_(make_demo_music(demo, mode)) {}
    void render_frame(Frame k, std::int16_t* out) override { renderer_.render_frame(k, out); }
    MusicPosition position(Frame k) const override {
        const synth::BeatRow br = synth::beat_row_at(demo_song().score, k);
        return {br.beat, br.row, -1};
    }
    std::string describe() const override { return "the built-in score"; }

  private:
    synth::Renderer renderer_;
};

} // namespace

std::unique_ptr<Soundtrack> make_soundtrack(const Demo& demo, EvalMode mode,
                                            const std::string& music_file) {
    if (music_file.empty()) return std::make_unique<SynthSoundtrack>(demo, mode);
    return make_music_soundtrack(load_music(music_file));
}

std::vector<std::int16_t> render_soundtrack(Soundtrack& sound, Frame from, Frame to,
                                            const std::function<void()>& between) {
    std::vector<std::int16_t> pcm(static_cast<std::size_t>(to - from + 1) * synth::kFrameValues);
    for (Frame f = from; f <= to; ++f) {
        if (between) between();
        sound.render_frame(f,
                           pcm.data() + static_cast<std::size_t>(f - from) * synth::kFrameValues);
    }
    return pcm;
}

} // namespace knot::cli
