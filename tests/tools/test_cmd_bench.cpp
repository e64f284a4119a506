// `knot bench --quick --json`: every figure of the report is present and
// positive. Its speed is the bench's business, not a test's.
#include "effects/demo.hpp"
#include "splines/segment.hpp"
#include "tests/support/files.hpp"
#include "tests/support/mini_json.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/cpu_model.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

using knot::test::Json;

namespace {

void check_positive(const Json& obj, const std::string& key) {
    CAPTURE(key);
    REQUIRE(obj.has(key));
    REQUIRE(obj[key].type == Json::Type::number);
    CHECK(obj[key].num > 0);
}

} // namespace

TEST_CASE("knot bench --quick --json reports every figure, each positive") {
    const auto r = knot::test::run_knot("bench --quick --json", "bench_quick");
    REQUIRE(r.status == 0);
    CHECK(r.err.empty());
    const Json j = knot::test::parse_json(r.out);
    check_positive(j, "cores");
    // The processor, as /proc/cpuinfo names it (cpu_model_from has its own tests).
    REQUIRE(j.has("cpu"));
    REQUIRE(j["cpu"].type == Json::Type::string);
    CHECK(j["cpu"].str == knot::cli::cpu_model());
    for (const char* k :
         {"precise_evals_per_s", "precise_scalar_evals_per_s", "truncating_evals_per_s",
          "float_evals_per_s", "precise_vs_float", "trackset_samples_per_s"})
        check_positive(j["spline"], k);
    // The path the bench measured is the one this CPU takes for its 3D segments.
    REQUIRE(j["spline"].has("precise_path"));
    CHECK(j["spline"]["precise_path"].str == knot::batch_path_name(knot::batch_path(3)));
    for (const char* torus : {"torus", "textured_torus", "envmap_torus"})
        for (const char* k : {"fps", "ms_per_frame"})
            check_positive(j[torus], k);
    check_positive(j, "textured_vs_untextured");
    check_positive(j, "envmap_vs_untextured");
    for (const char* k : {"ms_per_frame", "bytes_per_frame"})
        check_positive(j["png"], k);
    for (const char* k : {"fps_jobs1", "fps_jobsN", "jobs", "speedup", "frames", "seconds_jobsN"})
        check_positive(j["render"], k);
    check_positive(j, "peak_rss_mb");
    CHECK(j["render"]["jobs"].num == j["cores"].num);
    const auto& scenes = j["scenes"];
    REQUIRE(scenes.size() == knot::demo_scenes().size());
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        CHECK(scenes[i]["name"].str == knot::demo_scenes()[i].name);
        check_positive(scenes[i], "avg_ms");
        check_positive(scenes[i], "worst_ms");
        CHECK(scenes[i]["worst_ms"].num >= scenes[i]["avg_ms"].num);
    }
}

TEST_CASE("knot bench rejects unknown flags with exit status 2") {
    const auto r = knot::test::run_knot("bench --fast", "bench_badflag");
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    // --quick=0 ran the whole 40-second bench; a flag takes no value.
    const auto q = knot::test::run_knot("bench --quick=0", "bench_flagvalue");
    CHECK(q.status == 2);
    CHECK(q.out.empty());
    CHECK(q.err == "knot: --quick takes no value (see knot bench --help)\n");
}

TEST_CASE("knot bench whose render cannot write says why, in one line") {
    // $TMPDIR where no folder can be made.
    const auto r = knot::test::run_knot_env("env TMPDIR=/proc", "bench --quick", "bench_tmpdir");
    CHECK(r.status == 1);
    CHECK(r.err ==
          "knot: bench: cannot create a temporary folder in /proc (No such file or directory)\n");
}

TEST_CASE("knot bench stopped by a signal while it renders leaves no frames behind") {
    const std::string dir = knot::test::fresh_dir("bench_signal");
    // Its frames go under $TMPDIR; the signal comes once the first is there.
    // The render lasts a fraction of a second: on a loaded machine bench can
    // finish before the signal lands (status 0, frames removed as usual), so
    // up to ten tries are made for one that is interrupted.
    REQUIRE(knot::test::run_bash(
                "d='" + dir + "'\nfor try in 1 2 3 4 5 6 7 8 9 10; do\nTMPDIR=\"$d\" '" +
                std::string(KNOT_BINARY) +
                "' bench --quick >/dev/null 2>\"$d/../bench_signal.err\" &\n"
                "p=$!\ni=0; until ls \"$d\"/knot-bench-*/frame_00000.png "
                ">/dev/null 2>&1 || [ $i -ge 3000 ]; do sleep 0.01; "
                "i=$((i+1)); done\n"
                "kill -TERM $p\nwait $p; s=$?; echo $s >\"$d/../bench_signal.status\"\n"
                "[ $s = 0 ] && [ -z \"$(ls -A \"$d\")\" ] || break\ndone\n") == 0);
    CHECK(knot::test::read_file(dir + "/../bench_signal.status") == "143\n");
    CHECK(knot::test::read_file(dir + "/../bench_signal.err") ==
          "knot bench: interrupted (signal 15)\n");
    CHECK(std::filesystem::is_empty(dir));
}
