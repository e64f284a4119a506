// `knot bench`: the performance report. Prints a table, or with --json one
// stable object; --quick shortens every measurement for smoke tests.
#include "tools/bench.hpp"
#include "tools/commands.hpp"
#include "tools/parse_args.hpp"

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
    const unsigned cores = std::thread::hardware_concurrency();
    const bench::SplineFigures sp = bench::bench_splines(slice);
    if (args.json) {
        std::printf("{\"cores\":%u,\"spline\":{\"precise_evals_per_s\":%s,\"truncating_evals_per_s\":%s,"
                    "\"float_evals_per_s\":%s,\"precise_vs_float\":%s}}\n",
                    cores, format_double(sp.precise_evals_per_s).c_str(),
                    format_double(sp.truncating_evals_per_s).c_str(),
                    format_double(sp.float_evals_per_s).c_str(),
                    format_double(sp.precise_vs_float).c_str());
        return 0;
    }
    std::printf("knot bench (%u cores)%s\n\n", cores, args.quick ? ", quick" : "");
    std::printf("spline evaluation (3D Hermite segments)\n");
    std::printf("  precise fixed point     %12.0f evals/s\n", sp.precise_evals_per_s);
    std::printf("  truncating fixed point  %12.0f evals/s\n", sp.truncating_evals_per_s);
    std::printf("  GLM float hermite       %12.0f evals/s\n", sp.float_evals_per_s);
    std::printf("  precise / float         %12.2fx  (goal >= 1.0)\n", sp.precise_vs_float);
    return 0;
}

} // namespace

void add_bench_command(CLI::App& app, Registry& registry) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* sub = app.add_subcommand("bench", "Measure spline, rasterizer, PNG and render speed");
    sub->add_flag("--json", args->json, "print one JSON object with every figure");
    sub->add_flag("--quick", args->quick, "finish in a few seconds (for smoke tests)");
    registry.add(sub, [args] { return run_bench(*args); });
}

} // namespace knot::cli
