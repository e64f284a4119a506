// knot_llvmpipe_bench: the reference figures for issue 11's speed goals.
// Mesa's llvmpipe (single-threaded: LP_NUM_THREADS=0) draws knot's bench
// torus untextured, textured and environment-mapped at 320x200, a glFinish
// per frame, in alternating rounds with knot's own renderer drawing the same
// frames, so that the ratios come from one run. scripts/bench-llvmpipe
// builds and runs it beside `knot bench`.
//
//   knot_llvmpipe_bench [--seconds S] [--json] [--png DIR]
//
// --png DIR writes frame 0 of each look from both renderers (DIR/llvmpipe_*.png,
// DIR/knot_*.png) and prints how many pixels differ, to show that both draw
// the same picture.
#include "bench/llvmpipe/egl_offscreen.hpp"
#include "bench/llvmpipe/torus_gl.hpp"
#include "engine/bench_scene.hpp"
#include "engine/png.hpp"
#include "tools/bench.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using namespace knot;

struct Args {
    double seconds = 3.0; // per contender, over all its rounds
    bool json = false;
    std::string png_dir;
};

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string s = argv[i];
        const bool has_value = i + 1 < argc;
        if (s == "--json") {
            a.json = true;
        } else if (s == "--seconds" && has_value) {
            char* end = nullptr;
            a.seconds = std::strtod(argv[++i], &end);
            if (*end != '\0' || !(a.seconds > 0 && a.seconds <= 600))
                throw std::invalid_argument("--seconds takes a number of seconds, 0 < S <= 600");
        } else if (s == "--png" && has_value) {
            a.png_dir = argv[++i];
        } else {
            throw std::invalid_argument(
                "unknown or incomplete option '" + s +
                "' (usage: knot_llvmpipe_bench [--seconds S] [--json] [--png DIR])");
        }
    }
    return a;
}

constexpr TorusLook kLooks[] = {TorusLook::gouraud, TorusLook::textured, TorusLook::envmap};
constexpr const char* kNames[] = {"torus", "textured_torus", "envmap_torus"};

// Frame 0 of each look from both renderers, and the pixels that differ by
// more than `tolerance` in some channel (the two pipelines round differently).
void compare_pictures(const llvmpipe::Offscreen& o, const TorusBench (&benches)[3],
                      const llvmpipe::GlTorus (&gl)[3], const std::string& dir) {
    auto fb = std::make_unique<Framebuffer>();
    for (int k = 0; k < 3; ++k) {
        llvmpipe::draw_torus(gl[k], benches[k], 0);
        const std::vector<Pixel> mesa = llvmpipe::read_frame(o);
        render_torus_bench(benches[k], 0, *fb);
        write_png(dir + "/llvmpipe_" + kNames[k] + ".png", mesa.data(), kScreenW, kScreenH,
                  kScreenW);
        write_png(dir + "/knot_" + kNames[k] + ".png", *fb);
        int differ = 0, covered = 0;
        for (int i = 0; i < kScreenPixels; ++i) {
            const Pixel a = mesa[static_cast<std::size_t>(i)],
                        b = fb->color[static_cast<std::size_t>(i)];
            covered += b != benches[k].background;
            int worst = 0;
            for (int s : {16, 8, 0})
                worst = std::max(worst, std::abs(int((a >> s) & 255) - int((b >> s) & 255)));
            differ += worst > 8;
        }
        std::fprintf(
            stderr,
            "%s: %d of knot's %d torus pixels differ from llvmpipe's by more than 8 levels\n",
            kNames[k], differ, covered);
    }
}

} // namespace

int main(int argc, char** argv) {
    try {
        const Args args = parse(argc, argv);
        // Single-threaded llvmpipe unless the caller says otherwise.
        setenv("LP_NUM_THREADS", "0", 0);
        setenv("GALLIUM_DRIVER", "llvmpipe", 0);
        llvmpipe::Offscreen o = llvmpipe::open_offscreen(kScreenW, kScreenH);
        const std::string renderer = llvmpipe::renderer_name();
        if (renderer.find("llvmpipe") == std::string::npos)
            throw std::runtime_error("the OpenGL ES renderer is '" + renderer + "', not llvmpipe");
        const TorusBench benches[3] = {make_torus_bench(kLooks[0]), make_torus_bench(kLooks[1]),
                                       make_torus_bench(kLooks[2])};
        llvmpipe::GlTorus gl[3] = {llvmpipe::upload_torus(benches[0], kLooks[0]),
                                   llvmpipe::upload_torus(benches[1], kLooks[1]),
                                   llvmpipe::upload_torus(benches[2], kLooks[2])};
        if (!args.png_dir.empty()) compare_pictures(o, benches, gl, args.png_dir);

        auto fb = std::make_unique<Framebuffer>();
        int f[6] = {};
        const std::vector<double> r = bench::best_rates(
            6 * args.seconds, 6, 10, [&] { llvmpipe::draw_torus(gl[0], benches[0], f[0]++); },
            [&] { render_torus_bench(benches[0], f[1]++, *fb); },
            [&] { llvmpipe::draw_torus(gl[1], benches[1], f[2]++); },
            [&] { render_torus_bench(benches[1], f[3]++, *fb); },
            [&] { llvmpipe::draw_torus(gl[2], benches[2], f[4]++); },
            [&] { render_torus_bench(benches[2], f[5]++, *fb); });
        const char* threads = std::getenv("LP_NUM_THREADS");
        if (args.json) {
            std::string s =
                "{\"renderer\":\"" + renderer + "\",\"lp_num_threads\":\"" + threads + "\"";
            for (int k = 0; k < 3; ++k)
                s += std::string(",\"") + kNames[k] +
                     "\":{\"llvmpipe_fps\":" + std::to_string(r[2 * k]) +
                     ",\"knot_fps\":" + std::to_string(r[2 * k + 1]) +
                     ",\"knot_vs_llvmpipe\":" + std::to_string(r[2 * k + 1] / r[2 * k]) + "}";
            std::printf("%s}\n", s.c_str());
        } else {
            std::printf("%s, LP_NUM_THREADS=%s, 320x200, glFinish per frame\n", renderer.c_str(),
                        threads);
            std::printf("  %-16s %12s %12s %10s\n", "", "llvmpipe fps", "knot fps",
                        "knot/llvmpipe");
            for (int k = 0; k < 3; ++k)
                std::printf("  %-16s %12.0f %12.0f %9.2fx\n", kNames[k], r[2 * k], r[2 * k + 1],
                            r[2 * k + 1] / r[2 * k]);
        }
        for (auto& t : gl)
            llvmpipe::release_torus(t);
        llvmpipe::close_offscreen(o);
        return 0;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "knot_llvmpipe_bench: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "knot_llvmpipe_bench: %s\n", e.what());
        return 1;
    }
}
