// `knot bench`: the performance report. Prints a table, or with --json one
// stable object; --quick shortens every measurement for smoke tests.
#include "tools/bench.hpp"
#include "tools/commands.hpp"
#include "tools/cpu_model.hpp"
#include "tools/interrupt.hpp"
#include "tools/json_writer.hpp"
#include "tools/parse_args.hpp"

#include "effects/demo.hpp"
#include "splines/track.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

namespace knot::cli {

namespace {

struct BenchArgs {
    bool json = false;
    bool quick = false;
};

int run_bench(const BenchArgs& args) {
    const double slice = args.quick ? 0.05 : 0.5;
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const std::string cpu = cpu_model();
    const bench::SplineFigures sp = bench::bench_splines(slice);
    const double trackset = bench::bench_trackset(slice);
    const bench::TorusSet tori = bench::bench_torus(args.quick ? 0.3 : 3.0);
    const bench::TorusFigures& torus = tori.gouraud;
    const std::vector<bench::SceneFigures> scenes =
        bench::bench_scenes(args.quick ? 25 : 1, args.quick ? 1 : 3);
    const bench::PngFigures png = bench::bench_png(args.quick ? 8 : 64);
    const int last = args.quick ? 99 : demo_frame_count() - 1;
    const bench::RenderRun one = bench::bench_render_run(1, last);
    const bench::RenderRun many = bench::bench_render_run(cores, last);
    const double peak = std::max(one.peak_rss_mb, many.peak_rss_mb);
    const bench::AudioFigures audio = bench::bench_audio(args.quick ? 1 : 3);

    if (args.json) {
        JsonWriter j;
        j.begin_object().member("cpu", cpu).member("cores", cores);
        j.key("spline").begin_object();
        j.member("precise_path", sp.precise_path)
            .member("precise_evals_per_s", sp.precise_evals_per_s)
            .member("precise_scalar_evals_per_s", sp.precise_scalar_evals_per_s)
            .member("truncating_evals_per_s", sp.truncating_evals_per_s)
            .member("float_evals_per_s", sp.float_evals_per_s)
            .member("precise_vs_float", sp.precise_vs_float)
            .member("trackset_samples_per_s", trackset)
            .end_object();
        const auto fig = [&j](const char* name, const bench::TorusFigures& f) {
            j.key(name)
                .begin_object()
                .member("fps", f.fps)
                .member("ms_per_frame", f.ms_per_frame)
                .end_object();
        };
        fig("torus", torus);
        fig("textured_torus", tori.textured);
        fig("envmap_torus", tori.envmap);
        j.member("textured_vs_untextured", tori.textured.fps / torus.fps)
            .member("envmap_vs_untextured", tori.envmap.fps / torus.fps);
        j.key("scenes").begin_array();
        for (const bench::SceneFigures& sc : scenes)
            j.begin_object()
                .member("name", sc.name)
                .member("avg_ms", sc.avg_ms)
                .member("worst_ms", sc.worst_ms)
                .end_object();
        j.end_array();
        j.key("png")
            .begin_object()
            .member("ms_per_frame", png.ms_per_frame)
            .member("bytes_per_frame", png.bytes_per_frame)
            .end_object();
        j.key("render")
            .begin_object()
            .member("frames", one.frames)
            .member("fps_jobs1", one.fps)
            .member("fps_jobsN", many.fps)
            .member("jobs", cores)
            .member("speedup", many.fps / one.fps)
            .member("seconds_jobsN", many.seconds)
            .end_object();
        j.key("audio")
            .begin_object()
            .member("seconds_per_demo", audio.seconds_per_demo)
            .member("realtime_factor", audio.realtime_factor)
            .end_object();
        j.member("peak_rss_mb", peak).end_object();
        std::printf("%s\n", j.text().c_str());
        return 0;
    }
    // Each goal met or not: a miss is marked on its line and counted at the end.
    int missed = 0;
    const auto goal = [&missed](bool met) {
        missed += met ? 0 : 1;
        return met ? "" : "  MISSED";
    };
    std::printf("knot bench (%s, %d cores)%s\n\n", cpu.c_str(), cores,
                args.quick ? ", quick: short runs" : "");
    std::printf("spline evaluation (3D Hermite, in batches of %zu)  goal\n", kSampleBatch);
    std::printf("  precise fixed point     %12.0f evals/s   (%s path)\n", sp.precise_evals_per_s,
                sp.precise_path);
    std::printf("    its scalar path       %12.0f evals/s\n", sp.precise_scalar_evals_per_s);
    std::printf("  truncating fixed point  %12.0f evals/s\n", sp.truncating_evals_per_s);
    std::printf("  GLM float hermite       %12.0f evals/s\n", sp.float_evals_per_s);
    std::printf("  precise / float         %12.2fx        >= 1.0%s\n", sp.precise_vs_float,
                goal(sp.precise_vs_float >= 1.0));
    std::printf("  whole track set, 1 frame %11.0f /s\n\n", trackset);
    std::printf("rasterizer: 96x24 torus, 4608 Gouraud triangles, z-buffered, 1 thread\n");
    std::printf("  %12.0f frames/s  %8.3f ms/frame      >= 2200 fps (3x llvmpipe's ~730)%s\n",
                torus.fps, torus.ms_per_frame, goal(torus.fps >= 2200));
    std::printf("  textured (256x256, 4x1 repeats, perspective, nearest)\n");
    std::printf("  %12.0f frames/s  %8.3f ms/frame  %5.2fx untextured   >= 0.6x%s\n",
                tori.textured.fps, tori.textured.ms_per_frame, tori.textured.fps / torus.fps,
                goal(tori.textured.fps >= 0.6 * torus.fps));
    std::printf("  environment-mapped (256x256 chrome sphere map)\n");
    std::printf("  %12.0f frames/s  %8.3f ms/frame  %5.2fx untextured   >= 0.6x%s\n\n",
                tori.envmap.fps, tori.envmap.ms_per_frame, tori.envmap.fps / torus.fps,
                goal(tori.envmap.fps >= 0.6 * torus.fps));
    std::printf("demo scenes (CPU ms of the drawing thread, %s)\n",
                args.quick ? "every 25th frame, one pass" : "each frame's best of 3 passes");
    std::printf("  %-22s %8s   %8s\n", "", "avg ms", "worst ms");
    for (const auto& sc : scenes)
        std::printf("  %-22s %8.3f   %8.3f       worst <= 2 ms%s\n", sc.name.c_str(), sc.avg_ms,
                    sc.worst_ms, goal(sc.worst_ms <= 2.0));
    std::printf("\nPNG encoding\n  %8.3f ms/frame   %8.0f bytes/frame     <= 1.5 ms%s\n\n",
                png.ms_per_frame, png.bytes_per_frame, goal(png.ms_per_frame <= 1.5));
    std::printf("render to PNG (%d frames, knot render)\n", one.frames);
    std::printf("  --jobs 1   %8.1f frames/s\n", one.fps);
    // The speed-up goal needs a second core; the whole-demo time a full run.
    const bool whole = !args.quick;
    std::printf(
        "  --jobs %-3d %8.1f frames/s  (%.2fs)  speed-up %.2fx   >= 1.8x%s, whole demo < 10 s%s\n",
        cores, many.fps, many.seconds, many.fps / one.fps,
        cores < 2 ? " (one core: not measured)" : goal(many.fps >= 1.8 * one.fps),
        whole ? goal(many.seconds < 10.0) : " (not measured by --quick)");
    std::printf("  peak memory %6.1f MB                          < 64 MB%s\n", peak,
                goal(peak < 64.0));
    std::printf("\nsoundtrack (the whole demo's music, 48000 Hz stereo, 1 thread)\n");
    std::printf("  %8.3f s   %8.0fx real time                 >= 200x%s\n", audio.seconds_per_demo,
                audio.realtime_factor, goal(audio.realtime_factor >= 200));
    std::printf("\n%s\n", missed == 0
                              ? "every goal met"
                              : (std::to_string(missed) + (missed == 1 ? " goal" : " goals") +
                                 " missed (marked MISSED)")
                                    .c_str());
    return 0;
}

} // namespace

void add_bench_command(CLI::App& app, Registry& registry) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* sub = app.add_subcommand(
        "bench", "Measure spline, rasterizer, scene, PNG, render and synth speed");
    sub->add_flag("--json", args->json, "print one JSON object with every figure");
    sub->add_flag("--quick", args->quick, "finish in a few seconds (for smoke tests)");
    registry.add(sub, [args] {
        try {
            return run_bench(*args);
        } catch (const Interrupted& stop) { // its temporary folder is removed
            std::fprintf(stderr, "knot bench: interrupted (signal %d)\n", stop.signal);
            return 128 + stop.signal;
        }
    });
}

} // namespace knot::cli
