// The interpolation table (splines/interp.hpp) and the ramp kind: every row
// is reachable by name, documented, and behaves as its shape says in both
// modes; ramp is exact against a double-precision model of p0 + (p1-p0) tau^2.
#include "splines/interp.hpp"
#include "splines/track.hpp"
#include "splines/track_file.hpp"

#include "test_track_util.hpp"
#include "tests/support/files.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <string>

using namespace knot;
using knot::test::at;
using knot::test::Rng;
using knot::test::track1;

TEST_CASE("every row of the table has its own name, which parses back to it") {
    std::set<std::string> names;
    for (const InterpInfo& info : kInterps) {
        CAPTURE(info.name);
        CHECK(names.insert(info.name).second);
        Interp back = Interp::count;
        CHECK(interp_from_name(info.name, back));
        CHECK(back == info.kind);
        CHECK(&interp_info(info.kind) == &info);
    }
    CHECK(names.size() == static_cast<std::size_t>(kInterpCount));
    CHECK(std::string(interp_name(Interp::count)) == "unknown");
    CHECK(interp_name_list() ==
          "step, linear, smooth, hermite, bezier, catmull-rom, tcb, auto-clamped or ramp");
    CHECK(interp_numbers_list() == "hermite or bezier");
}

TEST_CASE("docs/tracks.md has a row for every kind") {
    const std::string docs =
        knot::test::read_file(std::string(KNOT_TEST_DATA_DIR) + "/../docs/tracks.md");
    for (const InterpInfo& info : kInterps) {
        CAPTURE(info.name);
        CHECK(docs.find("| `" + std::string(info.name) + "` |") != std::string::npos);
    }
}

TEST_CASE("every kind in linear mode is a straight line, except a hold") {
    for (const InterpInfo& info : kInterps) {
        CAPTURE(info.name);
        Track t = track1({{0, 0, info.kind}, {10, 1000}});
        build_track(t);
        // 1000 * 3 / 10 = 300; a hold keeps 0.
        CHECK(at(t, 3, EvalMode::linear) == (info.shape == SegmentShape::hold ? 0 : 300));
        CHECK(at(t, 10, EvalMode::linear) == 1000);
        CHECK(at(t, 10) == 1000);
    }
}

TEST_CASE("every kind through a track file: parsed by name, written back the same") {
    for (const InterpInfo& info : kInterps) {
        CAPTURE(info.name);
        const std::string text = "track a q=4\n 0 -100 " + std::string(info.name) + "\n 50 100\n";
        const ParsedTracks p = parse_track_file(text, "k.tracks");
        REQUIRE(p.ok());
        CHECK(p.set.tracks[0].keys[0].interp == info.kind);
        const ParsedTracks back = parse_track_file(write_track_file(p.set), "w.tracks");
        REQUIRE(back.ok());
        CHECK(same_definition(p.set.tracks[0], back.set.tracks[0]));
    }
}

TEST_CASE("ramp: hand-computed values, flat at the start") {
    Track t = track1({{0, 0, Interp::ramp}, {4, 1000, Interp::ramp}, {8, 0}});
    build_track(t);
    CHECK(at(t, 1) == 63);  // 1000 / 16 = 62.5, halves up
    CHECK(at(t, 2) == 250); // 1000 / 4
    CHECK(at(t, 3) == 563); // 562.5
    CHECK(at(t, 4) == 1000);
    CHECK(at(t, 5) == 938); // 1000 - 62.5 = 937.5
    CHECK(at(t, 7) == 438); // 1000 - 562.5 = 437.5
    CHECK(at(t, 2, EvalMode::linear) == 500);
    double v[kMaxDims];
    sample_derivative(t, 0, EvalMode::spline, v);
    CHECK(v[0] == 0.0); // flat at the start
    sample_derivative(t, 3, EvalMode::spline, v);
    CHECK(v[0] == 375.0); // 2 * 1000 * 0.75 / 4 frames
}

TEST_CASE("ramp builds where its Hermite rows would leave int16") {
    // g1 = 2 (p1 - p0) = 120000 does not fit int16; the values all do.
    Track t = track1({{0, -30000, Interp::ramp}, {2, 30000}});
    CHECK(try_build_track(t).empty());
    CHECK(t.segments[0].kind == SegmentKind::basis);
    CHECK(at(t, 1) == -15000); // -30000 + 60000 / 4
    Track h = track1({{0, -30000, Interp::hermite}, {2, 30000}});
    h.keys[0].tangent_in[0] = 32767;
    CHECK(try_build_track(h).empty()); // hermite with g1 = 32767 is fine too
    const std::string text = "track a\n 0 -32768 ramp\n 1000 32767\n";
    const ParsedTracks p = parse_track_file(text, "r.tracks");
    CHECK(p.ok());
}

TEST_CASE("ramp is the correctly rounded p0 + (p1-p0) tau^2 at every frame") {
    Rng rng(31);
    for (int n = 0; n < 400; ++n) {
        const bool angle = n % 4 == 0;
        Track t;
        t.name = std::string("r");
        t.dims = 1 + n % 3;
        t.angle = angle;
        const int nkeys = 2 + n % 5;
        Frame f = rng.range(-100, 100);
        for (int i = 0; i < nkeys; ++i) {
            Key k;
            k.frame = f;
            f += rng.range(1, 400);
            k.interp = Interp::ramp;
            for (int d = 0; d < t.dims; ++d)
                k.value[static_cast<std::size_t>(d)] =
                    angle ? (i == 0 ? rng.range(-1000000, 1000000)
                                    : t.keys.back().value[static_cast<std::size_t>(d)] +
                                          rng.range(-32768, 32767))
                          : rng.range(-32768, 32767);
            t.keys.push_back(k);
        }
        REQUIRE(try_build_track(t).empty());
        for (std::size_t i = 0; i + 1 < t.keys.size(); ++i) {
            const Key &a = t.keys[i], &b = t.keys[i + 1];
            const std::int64_t len = b.frame - a.frame;
            for (Frame g = a.frame; g < b.frame; ++g) {
                // The contract: t = round((g - f0) 2^15 / len), halves up, then
                // the exact value at t / 2^15, rounded half up. In double every
                // product here is exact (|span| t^2 < 2^47).
                const double tt = std::floor(static_cast<double>(g - a.frame) * 32768.0 /
                                                 static_cast<double>(len) +
                                             0.5) /
                                  32768.0;
                const TrackValue v = sample(t, g, EvalMode::spline);
                for (int d = 0; d < t.dims; ++d) {
                    const auto du = static_cast<std::size_t>(d);
                    const double p0 = a.value[du], span = double(b.value[du]) - a.value[du];
                    const double exact = p0 + span * tt * tt;
                    CHECK(v[du] == static_cast<std::int32_t>(std::floor(exact + 0.5)));
                }
            }
        }
    }
}
