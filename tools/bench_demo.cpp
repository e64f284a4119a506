// Rasterizer, scene, track-set and PNG figures: the standard torus scene (one thread),
// every scene of the demo (average and worst frame), and PNG encoding of
// demo frames.
#include "tools/bench.hpp"

#include "effects/demo.hpp"
#include "engine/bench_scene.hpp"
#include "engine/png.hpp"
#include "splines/track_file.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <time.h>

namespace knot::bench {

namespace {

using clock = std::chrono::steady_clock;

double ms_since(clock::time_point start) {
    return std::chrono::duration<double, std::milli>(clock::now() - start).count();
}

// CPU time of the calling thread: time the scheduler gives other processes
// (two cores shared by many builds) does not count against a frame.
double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

DemoPtr builtin_demo() {
    const auto parsed = parse_track_file(default_tracks_text(), kDefaultTracksName);
    if (!parsed.ok()) throw std::runtime_error("bench: the built-in tracks do not parse");
    return make_demo(parsed.set);
}

} // namespace

double bench_trackset(double seconds) {
    const auto parsed = parse_track_file(default_tracks_text(), kDefaultTracksName);
    std::vector<TrackValue> values;
    const Frame count = demo_frame_count();
    Frame f = 0;
    volatile std::int32_t sink = 0;
    const std::vector<double> r = best_rates(seconds, 5, 256, [&] {
        sample_all(parsed.set, f, EvalMode::spline, values);
        sink = sink + values[0][0];
        f = (f + 37) % count;
    });
    (void)sink;
    return r[0];
}

TorusSet bench_torus(double seconds) {
    const TorusBench plain = make_torus_bench(TorusLook::gouraud);
    const TorusBench textured = make_torus_bench(TorusLook::textured);
    const TorusBench envmap = make_torus_bench(TorusLook::envmap);
    auto fb = std::make_unique<Framebuffer>();
    int a = 0, b = 0, c = 0;
    // Best of several rounds, as for the splines: noise only ever slows a round.
    const std::vector<double> r = best_rates(
        seconds, 5, 20, [&] { render_torus_bench(plain, a++, *fb); },
        [&] { render_torus_bench(textured, b++, *fb); },
        [&] { render_torus_bench(envmap, c++, *fb); });
    return {{r[0], 1000.0 / r[0]}, {r[1], 1000.0 / r[1]}, {r[2], 1000.0 / r[2]}};
}

std::vector<SceneFigures> bench_scenes(int stride, int passes) {
    const DemoPtr demo = builtin_demo();
    auto fb = std::make_unique<Framebuffer>();
    const std::vector<SceneInfo> scenes = demo_scenes();
    // best[s][k]: the k-th timed frame of scene s, its best pass. Whole passes
    // over the demo, so that one frame's tries lie seconds apart.
    std::vector<std::vector<double>> best(scenes.size());
    for (int pass = 0; pass < passes; ++pass)
        for (std::size_t s = 0; s < scenes.size(); ++s) {
            std::size_t k = 0;
            for (Frame i = scenes[s].first; i <= scenes[s].last; i += stride, ++k) {
                const double start = thread_cpu_ms();
                render_frame(*demo, i, {}, *fb);
                const double ms = thread_cpu_ms() - start;
                if (k == best[s].size()) best[s].push_back(ms);
                best[s][k] = std::min(best[s][k], ms);
            }
        }
    std::vector<SceneFigures> out;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        SceneFigures f;
        f.name = scenes[s].name;
        double total = 0;
        for (double ms : best[s]) {
            total += ms;
            f.worst_ms = std::max(f.worst_ms, ms);
        }
        f.avg_ms = best[s].empty() ? 0 : total / static_cast<double>(best[s].size());
        out.push_back(f);
    }
    return out;
}

PngFigures bench_png(int frames) {
    const DemoPtr demo = builtin_demo();
    auto fb = std::make_unique<Framebuffer>();
    const Frame count = demo_frame_count();
    double total_ms = 0, total_bytes = 0;
    for (int i = 0; i < frames; ++i) {
        render_frame(*demo, static_cast<Frame>(static_cast<long long>(count) * i / frames), {},
                     *fb);
        const auto start = clock::now();
        const auto bytes = encode_png(fb->color.data(), kScreenW, kScreenH, kScreenW);
        total_ms += ms_since(start);
        total_bytes += static_cast<double>(bytes.size());
    }
    return {total_ms / frames, total_bytes / frames};
}

} // namespace knot::bench
