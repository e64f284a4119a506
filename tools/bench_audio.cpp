// Soundtrack figures: the whole demo's music synthesised in order, frame by
// frame as the player and `knot render --wav` do, best of a few runs. It is
// timed in CPU seconds of this thread, so other busy processes on a shared
// machine slow the wall clock but not the figure.
#include "tools/bench.hpp"

#include "effects/demo_music.hpp"
#include "splines/track_file.hpp"

#include <algorithm>
#include <ctime>
#include <stdexcept>

namespace knot::bench {

namespace {
double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}
} // namespace

AudioFigures bench_audio(int runs) {
    const auto parsed = parse_track_file(default_tracks_text(), kDefaultTracksName);
    if (!parsed.ok()) throw std::runtime_error("bench: the built-in tracks do not parse");
    const DemoPtr demo = make_demo(parsed.set);
    const Frame frames = demo_frame_count();
    std::vector<std::int16_t> pcm(synth::kFrameValues);
    volatile std::int32_t sink = 0;
    double best = 1e30;
    for (int r = 0; r < runs; ++r) {
        const double start = cpu_seconds();
        synth::Renderer music = make_demo_music(*demo, EvalMode::spline);
        for (Frame f = 0; f < frames; ++f) {
            music.render_frame(f, pcm.data());
            sink = sink + pcm[0];
        }
        best = std::min(best, cpu_seconds() - start);
    }
    (void)sink;
    const double music_seconds = static_cast<double>(frames) / kFramesPerSecond;
    return {best, music_seconds / best};
}

} // namespace knot::bench
