// Tracks: each interpolation kind at exact frames, hold and loop, linear vs
// spline mode, angle tracks (many turns, shortest path), build errors, and the
// binary search against a linear scan.
#include "splines/track.hpp"

#include "test_track_util.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace knot;
using knot::test::at;
using knot::test::K;
using knot::test::track1;

TEST_CASE("step holds a key's value until the next key, in both modes") {
    Track t = track1({{0, 10, Interp::step}, {10, 20, Interp::step}, {20, -5}});
    build_track(t);
    CHECK(at(t, 0) == 10);
    CHECK(at(t, 9) == 10);
    CHECK(at(t, 10) == 20);
    CHECK(at(t, 19) == 20);
    CHECK(at(t, 20) == -5);
    CHECK(at(t, 9, EvalMode::linear) == 10);
    CHECK(at(t, 15, EvalMode::linear) == 20);
}

TEST_CASE("linear rounds half up") {
    Track t = track1({{0, 0}, {2, 1}, {4, 0}, {6, -1}, {10, 99}});
    build_track(t);
    CHECK(at(t, 1) == 1);  // 0.5 -> 1
    CHECK(at(t, 3) == 1);  // 0.5 -> 1
    CHECK(at(t, 5) == 0);  // -0.5 -> 0
    CHECK(at(t, 7) == 24); // -1 + 100/4 = 24
    CHECK(at(t, 8) == 49); // -1 + 50
}

TEST_CASE("smooth is smoothstep, flat at both keys") {
    Track t = track1({{0, 0, Interp::smooth}, {4, 1000}});
    build_track(t);
    CHECK(at(t, 1) == 156); // 1000 (3/16 - 2/64) = 156.25
    CHECK(at(t, 2) == 500);
    CHECK(at(t, 3) == 844); // 843.75
    CHECK(at(t, 1, EvalMode::linear) == 250);
    CHECK(t.segments[0].basis[2][0] == 0); // zero tangent at the start
}

TEST_CASE("hermite uses the key's explicit tangents") {
    Track t = track1({{0, 0, Interp::hermite}, {10, 50}});
    t.keys[0].tangent_out[0] = 10;
    t.keys[0].tangent_in[0] = 15;
    build_track(t);
    // The article's basis for p0=0, p1=50, g0=10, g1=15.
    CHECK(t.segments[0].basis[0][0] == -75);
    CHECK(t.segments[0].basis[1][0] == 115);
    CHECK(at(t, 5) == 24); // -75/8 + 115/4 + 5 = 24.375
}

TEST_CASE("bezier handles are offsets from their keys") {
    Track t = track1({{0, 100, Interp::bezier}, {10, 200}});
    t.keys[0].tangent_out[0] = 30; // P1 = 130
    t.keys[0].tangent_in[0] = -60; // P2 = 140
    build_track(t);
    // (100 + 3*130 + 3*140 + 200) / 8 = 138.75 at tau = 1/2
    CHECK(at(t, 5) == 139);
    CHECK(at(t, 10) == 200);
}

TEST_CASE("hold and loop outside the keys") {
    Track t = track1({{10, 100}, {20, 200}});
    build_track(t);
    CHECK(at(t, -1000) == 100);
    CHECK(at(t, 0) == 100);
    CHECK(at(t, 30) == 200);
    t.before = t.after = Extrapolation::loop;
    build_track(t);
    CHECK(at(t, 25) == 150);         // 25 -> 15
    CHECK(at(t, 5) == 150);          // 5 -> 15
    CHECK(at(t, 20) == 200);         // the last key itself
    CHECK(at(t, 30) == 100);         // 30 -> 10
    CHECK(at(t, -1) == 190);         // -1 -> 19
    CHECK(at(t, 2147483647) == 170); // 10 + (2147483637 mod 10) = 17
}

TEST_CASE("a single key holds everywhere, even with loop") {
    Track t = track1({{5, 42}});
    t.after = Extrapolation::loop;
    build_track(t);
    CHECK(at(t, 0) == 42);
    CHECK(at(t, 1000) == 42);
}

TEST_CASE("catmull-rom tangents on uneven spacing give one velocity at a key") {
    Track t = track1({{0, 0}, {10, 1000}, {40, 3000}, {50, 2000}}, Interp::catmull_rom, true);
    build_track(t);
    // Key 1: velocity (3000-0)/40 = 75 per frame.
    CHECK(t.segments[1].basis[2][0] == 2250); // g0 of segment 1 = 75 * 30
    const auto& b = t.segments[0].basis;
    CHECK(3 * b[0][0] + 2 * b[1][0] + b[2][0] == 750); // g1 of segment 0 = 75 * 10
    // End keys: the chord to the neighbour.
    CHECK(t.segments[0].basis[2][0] == 1000);
    const auto& e = t.segments[2].basis;
    CHECK(3 * e[0][0] + 2 * e[1][0] + e[2][0] == -1000);
}

TEST_CASE("tcb with T=C=B=0 is catmull-rom, tension scales the tangent") {
    Track cr = track1({{0, 0}, {10, 1000}, {40, 3000}, {50, 2000}}, Interp::catmull_rom, true);
    Track tcb = cr;
    for (Key& k : tcb.keys)
        k.interp = Interp::tcb;
    build_track(cr);
    build_track(tcb);
    for (std::size_t i = 0; i < cr.segments.size(); ++i)
        CHECK(cr.segments[i].basis == tcb.segments[i].basis);
    tcb.keys[1].tcb.tension = 2048; // 0.5
    build_track(tcb);
    CHECK(tcb.segments[1].basis[2][0] == 1125); // half of 2250
    const auto& b = tcb.segments[0].basis;
    CHECK(3 * b[0][0] + 2 * b[1][0] + b[2][0] == 375);
}

TEST_CASE("tcb continuity breaks the tangent, bias leans it") {
    Track t = track1({{0, 0}, {10, 1000}, {20, 1000}}, Interp::tcb, true);
    t.keys[1].tcb.continuity = 4096; // +1: out uses (1+C)(1+B) dprev = 2*1000, in uses dnext = 0
    build_track(t);
    CHECK(t.segments[1].basis[2][0] == 1000); // 2 * 1000 * 10/20
    const auto& b = t.segments[0].basis;
    CHECK(3 * b[0][0] + 2 * b[1][0] + b[2][0] == 0); // (1-C) dprev + (1+C) * 0
    t.keys[1].tcb = Tcb{0, 0, -4096}; // bias -1: all weight on the next delta, which is 0
    build_track(t);
    CHECK(t.segments[1].basis[2][0] == 0);
}

TEST_CASE("auto-clamped: a key at an extremum is flat, a steep key is clamped to 3x the chord") {
    Track t = track1({{0, 0}, {10, 100}, {20, 0}}, Interp::auto_clamped, true);
    build_track(t);
    CHECK(t.segments[1].basis[2][0] == 0);
    const auto& b = t.segments[0].basis;
    CHECK(3 * b[0][0] + 2 * b[1][0] + b[2][0] == 0);

    // Key 1: catmull-rom velocity (1010-0)/20 = 50.5 per frame, but the next
    // segment only rises 10 over 10 frames: out <= 30, so velocity 3 per frame.
    Track s = track1({{0, 0}, {10, 1000}, {20, 1010}, {30, 1020}}, Interp::auto_clamped, true);
    build_track(s);
    CHECK(s.segments[1].basis[2][0] == 30);
    const auto& c = s.segments[0].basis;
    CHECK(3 * c[0][0] + 2 * c[1][0] + c[2][0] == 30);
    for (Frame f = 10; f <= 20; ++f) {
        CHECK(at(s, f) >= 1000);
        CHECK(at(s, f) <= 1010);
    }
}

TEST_CASE("a closed loop uses the keys across the seam for its end tangents") {
    Track t = track1({{0, 0}, {10, 100}, {30, 50}, {40, 0}}, Interp::catmull_rom, true);
    t.after = Extrapolation::loop;
    build_track(t);
    // Key 0 (= key 3) sees key 2 before the seam and key 1 after it:
    // velocity (100 - 50) / (10 + 10) = 2.5 per frame, 25 over either segment.
    CHECK(t.segments[0].basis[2][0] == 25);
    const auto& e = t.segments[2].basis;
    CHECK(3 * e[0][0] + 2 * e[1][0] + e[2][0] == 25);
    t.after = Extrapolation::hold; // open: the chords
    build_track(t);
    CHECK(t.segments[0].basis[2][0] == 100);
}

TEST_CASE("linear mode turns splines into lines through the same keys") {
    Track t = track1({{0, 0}, {10, 1000}, {40, 3000}, {50, 2000}}, Interp::catmull_rom, true);
    build_track(t);
    CHECK(at(t, 5, EvalMode::linear) == 500);
    CHECK(at(t, 5) != 500);
    for (Frame f : {0, 10, 40, 50})
        CHECK(at(t, f) == at(t, f, EvalMode::linear));
}

TEST_CASE("angle tracks: many turns through relative segments") {
    Track t;
    t.name = std::string("spin");
    t.angle = true;
    // 12 keys 150 degrees apart: 1650 degrees, 4.58 turns, raw far beyond int16.
    for (int i = 0; i < 12; ++i) {
        Key k;
        k.frame = i * 25;
        k.value[0] = i * 27307; // 150.0018 degrees
        k.interp = Interp::catmull_rom;
        t.keys.push_back(k);
    }
    build_track(t);
    CHECK(at(t, 275) == 300377);
    CHECK(at(t, 250) == 273070);
    // Even spacing and even steps: catmull-rom is a straight line here.
    // t = round(12/25 * 32768) = 15729: 273070 + 27307 * 15729/32768 = 273070 + 13107.66.
    CHECK(at(t, 262) == 286178);
    CHECK(to_real(t, at(t, 275)) == doctest::Approx(4.583389).epsilon(1e-6));
}

TEST_CASE("angle tracks: a segment of more than half a turn is refused without shortest") {
    Track t;
    t.name = std::string("yaw");
    t.angle = true;
    Key a, b;
    a.value[0] = 60000;
    b.frame = 10;
    b.value[0] = 1000;
    t.keys = {a, b};
    CHECK_THROWS_WITH(build_track(t), "track 'yaw' key 0: angle segment to the next key spans "
                                      "-324.097 degrees in dimension 1 (expected a span within "
                                      "-180 .. 179.995 degrees; add a key in between)");
}

TEST_CASE("angle tracks: shortest takes each key to its nearest equivalent") {
    Track t;
    t.name = std::string("yaw");
    t.angle = true;
    t.shortest = true;
    Key a, b, c;
    a.value[0] = 60000;
    b.frame = 10;
    b.value[0] = 1000; // 60000 + 6536
    c.frame = 20;
    c.value[0] = 1000 + 32768; // exactly half a turn on: resolves to -180 degrees
    t.keys = {a, b, c};
    build_track(t);
    CHECK(t.resolved[1][0] == 66536);
    CHECK(t.resolved[2][0] == 66536 - 32768);
    CHECK(at(t, 5) == 63268);
    CHECK(t.keys[1].value[0] == 1000); // the keys themselves stay as written
}

TEST_CASE("plain tracks: a segment that overshoots int16 names its key") {
    Track t = track1({{0, 0}, {10, 30000, Interp::hermite}, {20, 32000}});
    t.name = std::string("zoom");
    t.keys[1].tangent_out[0] = 30000;
    t.keys[1].tangent_in[0] = 30000;
    t.keys[1].line = 7;
    const auto issues = try_build_track(t);
    REQUIRE(issues.size() == 1);
    CHECK(issues[0].key == 1);
    CHECK(issues[0].line == 7);
    CHECK(issues[0].message ==
          "segment to the next key overshoots the 16-bit range in dimension 1: reaches 33138");
    CHECK_FALSE(t.built);
    CHECK(at(t, 15) == 0); // an unbuilt track samples as zero
}

TEST_CASE("build checks keys") {
    Track t = track1({{0, 0}, {0, 1}});
    CHECK_THROWS_WITH(build_track(t), "track 't' key 1: key frame 0 is not after the previous key "
                                      "(expected a frame greater than 0)");
    Track e;
    e.name = std::string("empty");
    CHECK_THROWS_WITH(build_track(e),
                      "track 'empty': track has no keys (expected at least one key)");
    Track big = track1({{0, 40000}});
    CHECK_THROWS_WITH(build_track(big), "track 't' key 0: value 40000 out of range in dimension 1 "
                                        "(expected -32768 .. 32767)");
    Track tcb = track1({{0, 0}, {1, 1}});
    tcb.keys[0].tcb.bias = 5000;
    CHECK_THROWS_WITH(build_track(tcb), "track 't' key 0: tcb parameter 1.2207 out of range "
                                        "(expected -1 .. 1)");
}

TEST_CASE("build checks the track's own settings and every key's numbers, naming each") {
    struct Case {
        const char* what;
        void (*spoil)(Track&);
        std::string error;
    };
    const Case cases[] = {
        {"no dimensions", [](Track& t) { t.dims = 0; },
         "track 't': track has 0 dimensions (expected 1 .. 8)"},
        {"nine dimensions", [](Track& t) { t.dims = 9; },
         "track 't': track has 9 dimensions (expected 1 .. 8)"},
        {"Q16", [](Track& t) { t.q = 16; },
         "track 't': Q format 16 is not supported (expected q=0 .. q=15)"},
        {"negative Q", [](Track& t) { t.q = -1; },
         "track 't': Q format -1 is not supported (expected q=0 .. q=15)"},
        {"angle in Q8", [](Track& t) { t.angle = true, t.q = 8; },
         "track 't': an angle track has no Q format (expected q=0 with angle)"},
        {"shortest without angle", [](Track& t) { t.shortest = true; },
         "track 't': shortest applies to angle tracks only (expected angle together with "
         "shortest)"},
        {"rocket=hermite", [](Track& t) { t.rocket = Interp::hermite; },
         "track 't': rocket=hermite is not a Rocket kind (expected rocket=linear, catmull-rom, "
         "auto-clamped or tcb)"},
        {"too many keys",
         [](Track& t) {
             t.keys.resize(kMaxKeysPerTrack + 1);
             for (std::size_t i = 0; i < t.keys.size(); ++i)
                 t.keys[i].frame = static_cast<Frame>(i);
         },
         "track 't': track has 65537 keys (expected at most 65536)"},
        {"a frame past the limit", [](Track& t) { t.keys[1].frame = kFrameLimit + 1; },
         "track 't' key 1: key frame 33554433 out of range (expected a frame within -33554432 .. "
         "33554432)"},
        {"an unknown interpolation", [](Track& t) { t.keys[0].interp = Interp::count; },
         "track 't' key 0: unknown interpolation (expected one of the Interp values)"},
        {"a hermite tangent past int16",
         [](Track& t) { t.keys[0].interp = Interp::hermite, t.keys[0].tangent_in[0] = 40000; },
         "track 't' key 0: tangent 40000 out of the 16-bit range (expected -32768 .. 32767)"},
        {"a bezier handle past int16",
         [](Track& t) { t.keys[0].interp = Interp::bezier, t.keys[0].tangent_out[0] = -40000; },
         "track 't' key 0: handle -40000 out of the 16-bit range (expected -32768 .. 32767)"},
        {"an angle past its limit",
         [](Track& t) { t.angle = true, t.keys[1].value[0] = kAngleLimit + 1; },
         // 2^30 + 1 binary angles, 65536 a turn: 5898240 + 0.0055 degrees
         // (0.005 degrees is 0.91 units, the shortest decimal that reads back as 1).
         "track 't' key 1: value 5898240.005 degrees out of range in dimension 1 (expected "
         "-5898240 .. 5898240 degrees)"},
        {"shortest beyond the limit",
         [](Track& t) {
             t.angle = t.shortest = true;
             t.keys[0].value[0] = kAngleLimit - 100;
             t.keys[1].value[0] = kAngleLimit - 100 + 200 - kAngleTurn; // 200 on, the short way
         },
         // 2^30 + 100 binary angles: 5898240 + 0.549 degrees, written as the
         // shortest decimal that reads back as them (0.55 degrees: 100.1 units).
         "track 't' key 1: shortest path takes the angle to 5898240.55 degrees (expected "
         "unwrapped angles within -5898240 .. 5898240 degrees)"},
    };
    for (const Case& c : cases) {
        const std::string what = c.what;
        CAPTURE(what);
        Track t = track1({{0, 0}, {10, 100}});
        c.spoil(t);
        CHECK_THROWS_WITH(build_track(t), c.error.c_str());
        CHECK_FALSE(t.built);
    }
}

TEST_CASE("automatic tangents beyond int16 are refused") {
    Track t = track1({{0, -32000}, {1, 32000}, {100, 32000}}, Interp::catmull_rom, true);
    CHECK_THROWS_WITH(build_track(t),
                      "track 't' key 0: automatic tangent 64000 out of the 16-bit range in "
                      "dimension 1 (expected a value within -32768 .. 32767; move the keys closer "
                      "or use gentler tangents)");
}

TEST_CASE("to_real and multi-dimensional samples") {
    Track t;
    t.name = std::string("pos");
    t.dims = 3;
    t.q = 8;
    Key a, b;
    a.value = {0, 256, -512};
    b.frame = 2;
    b.value = {640, 256, 0};
    t.keys = {a, b};
    build_track(t);
    const TrackValue v = sample(t, 1, EvalMode::spline);
    CHECK(v[0] == 320);
    CHECK(v[1] == 256);
    CHECK(v[2] == -256);
    CHECK(to_real(t, 640) == 2.5);
    Track ang;
    ang.angle = true;
    CHECK(to_real(ang, 16384) == 0.25);
}

TEST_CASE("a track set finds tracks by name and samples them all") {
    TrackSet set;
    set.tracks.push_back(track1({{0, 1}}));
    set.tracks.push_back(track1({{0, 2}}));
    set.tracks[1].name = std::string("b");
    for (Track& t : set.tracks)
        build_track(t);
    CHECK(set.find("t") == 0);
    CHECK(set.find("b") == 1);
    CHECK(set.find("c") == -1);
    std::vector<TrackValue> out;
    sample_all(set, 0, EvalMode::spline, out);
    REQUIRE(out.size() == 2);
    CHECK(out[0][0] == 1);
    CHECK(out[1][0] == 2);
}

TEST_CASE("interpolation names round trip") {
    for (int i = 0; i < kInterpCount; ++i) {
        Interp back = Interp::step;
        CHECK(interp_from_name(interp_name(static_cast<Interp>(i)), back));
        CHECK(static_cast<int>(back) == i);
    }
    Interp x = Interp::step;
    CHECK_FALSE(interp_from_name("cubic", x));
    CHECK(std::string(interp_name(Interp::auto_clamped)) == "auto-clamped");
}
