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

namespace knot::bench {

namespace {

using clock = std::chrono::steady_clock;

double ms_since(clock::time_point start) {
    return std::chrono::duration<double, std::milli>(clock::now() - start).count();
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
        [&] { render_torus_bench(textured, b++, *fb); }, [&] { render_torus_bench(envmap, c++, *fb); });
    return {{r[0], 1000.0 / r[0]}, {r[1], 1000.0 / r[1]}, {r[2], 1000.0 / r[2]}};
}

std::vector<SceneFigures> bench_scenes(int stride) {
    const DemoPtr demo = builtin_demo();
    auto fb = std::make_unique<Framebuffer>();
    std::vector<SceneFigures> out;
    for (const SceneInfo& s : demo_scenes()) {
        SceneFigures f;
        f.name = s.name;
        double total = 0;
        int n = 0;
        for (Frame i = s.first; i <= s.last; i += stride) {
            const auto start = clock::now();
            render_frame(*demo, i, {}, *fb);
            const double ms = ms_since(start);
            total += ms;
            f.worst_ms = std::max(f.worst_ms, ms);
            ++n;
        }
        f.avg_ms = n ? total / n : 0;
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
        render_frame(*demo, static_cast<Frame>(static_cast<long long>(count) * i / frames), {}, *fb);
        const auto start = clock::now();
        const auto bytes = encode_png(fb->color.data(), kScreenW, kScreenH, kScreenW);
        total_ms += ms_since(start);
        total_bytes += static_cast<double>(bytes.size());
    }
    return {total_ms / frames, total_bytes / frames};
}

} // namespace knot::bench
