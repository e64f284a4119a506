// Pieces of `knot bench`: each measures one thing and returns its figures.
// Timing uses the wall clock, which is fine here: a bench is not a frame.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace knot::bench {

// Runs fn() in batches until `seconds` have passed; returns calls per second.
template <class Fn> double rate(double seconds, long long batch, Fn&& fn) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    long long calls = 0;
    double elapsed = 0;
    do {
        for (long long i = 0; i < batch; ++i)
            fn();
        calls += batch;
        elapsed = std::chrono::duration<double>(clock::now() - start).count();
    } while (elapsed < seconds);
    return static_cast<double>(calls) / elapsed;
}

// Measures several functions in alternating short rounds and keeps each one's
// best round: a busy machine slows a round, never speeds it up, so the best
// rounds of the contenders are the fairest ratio one run can give.
template <class... Fns>
std::vector<double> best_rates(double seconds, int rounds, long long batch, Fns&&... fns) {
    std::vector<double> best(sizeof...(Fns), 0.0);
    for (int r = 0; r < rounds; ++r) {
        std::size_t i = 0;
        ((best[i] = std::max(best[i], rate(seconds / rounds, batch, fns)), ++i), ...);
    }
    return best;
}

struct SplineFigures {
    const char* precise_path = ""; // batch_path_name: how this CPU evaluates
    double precise_evals_per_s = 0;
    double precise_scalar_evals_per_s = 0; // the scalar path, where that is not it
    double truncating_evals_per_s = 0;
    double float_evals_per_s = 0;
    double precise_vs_float = 0;
};

SplineFigures bench_splines(double seconds);
// Sampling every track of the demo for one frame (binary searches included).
double bench_trackset(double seconds);

struct TorusFigures {
    double fps = 0;
    double ms_per_frame = 0;
};
// The bench torus untextured, textured and environment-mapped, measured in
// alternating rounds so their ratios come from one run.
struct TorusSet {
    TorusFigures gouraud, textured, envmap;
};
TorusSet bench_torus(double seconds);

struct SceneFigures {
    std::string name;
    double avg_ms = 0;
    double worst_ms = 0;
};
// Every `stride`-th frame of every scene, in CPU time of the rendering
// thread; each frame's best of `passes` passes over the demo (a busy machine
// only ever slows a frame, so the best pass is the frame's own cost).
std::vector<SceneFigures> bench_scenes(int stride, int passes);

struct PngFigures {
    double ms_per_frame = 0;
    double bytes_per_frame = 0;
};
PngFigures bench_png(int frames);

struct RenderRun {
    int frames = 0;
    double seconds = 0;
    double fps = 0;
    double peak_rss_mb = 0;
};
// `knot render --jobs J --to LAST` in a child process, into a temporary folder.
RenderRun bench_render_run(int jobs, int last_frame);

struct AudioFigures {
    double seconds_per_demo = 0; // CPU seconds synthesising the whole soundtrack, one thread
    double realtime_factor = 0;  // seconds of music per second of work
};
// The demo's soundtrack, best of `runs` runs.
AudioFigures bench_audio(int runs);

} // namespace knot::bench
