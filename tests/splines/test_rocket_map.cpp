// Rocket <-> knot: rows and frames, names per dimension, exact value rounding,
// Rocket's own curve, export notes, import (merging dimensions, keeping what
// the editor does not touch) and the .track binary files. Expected values are
// worked out by hand in the comments.
#include "splines/rocket_map.hpp"
#include "splines/rocket_track_file.hpp"
#include "splines/track_file.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <string>
#include <vector>

using namespace knot;

namespace {

Track parse_one(const std::string& text) {
    const ParsedTracks p = parse_track_file(text, "t.tracks");
    REQUIRE_MESSAGE(p.ok(), (p.diagnostics.empty() ? "" : p.diagnostics.front().text()));
    REQUIRE(p.set.tracks.size() == 1);
    return p.set.tracks.front();
}

// The export of a track file's tracks through its own timeline.
RocketExport export_text(const std::string& text) {
    const ParsedTracks p = parse_track_file(text, "t.tracks");
    REQUIRE(p.ok());
    return export_rocket(p.set, p.set.timeline);
}

bool has_note(const std::vector<std::string>& notes, const std::string& text) {
    for (const std::string& n : notes)
        if (n == text) return true;
    return false;
}

} // namespace

TEST_CASE("rows and frames: 125 bpm, 8 rows a beat is 3 frames a row") {
    const Timeline c;
    CHECK(row_to_frame(c, 0) == 0);
    CHECK(row_to_frame(c, 10) == 30);
    CHECK(frame_to_row(c, 29) == 9);
    CHECK(frame_to_row(c, 30) == 10);
    std::int64_t row = -1;
    CHECK(frame_on_row(c, 6, row));
    CHECK(row == 2);
    CHECK_FALSE(frame_on_row(c, 7, row)); // 7/3 = 2.33: nearest row 2
    CHECK(row == 2);
    CHECK_FALSE(frame_on_row(c, 8, row)); // 2.67: nearest row 3
    CHECK(row == 3);
}

TEST_CASE("rows and frames: 120 bpm, 4 rows a beat is 6.25 frames a row, halves up") {
    const Timeline c{50, {120, 1}, {4, 1}};
    CHECK(row_to_frame(c, 1) == 6);  // 6.25
    CHECK(row_to_frame(c, 2) == 13); // 12.5 rounds up
    CHECK(row_to_frame(c, 3) == 19); // 18.75
    CHECK(frame_to_row(c, 13) == 2); // 13 * 8 / 50 = 2.08
    std::int64_t row = 0;
    CHECK(frame_on_row(c, 13, row));
    CHECK(row == 2);
    CHECK_FALSE(frame_on_row(c, 12, row));
}

TEST_CASE("rows shorter than a frame: 125 bpm, 32 rows a beat") {
    const Timeline c{50, {125, 1}, {32, 1}}; // 0.75 frames a row
    CHECK(row_to_frame(c, 1) == 1);          // 0.75
    CHECK(row_to_frame(c, 2) == 2);          // 1.5 rounds up
    std::int64_t row = 0;
    CHECK(frame_on_row(c, 1, row));
    CHECK(row == 1);
}

TEST_CASE("Rocket names per dimension") {
    Track t;
    t.name = "cam";
    CHECK(rocket_names(t) == std::vector<std::string>{"cam"});
    t.dims = 3;
    CHECK(rocket_names(t) == std::vector<std::string>{"cam.x", "cam.y", "cam.z"});
    t.dims = 4;
    CHECK(rocket_names(t).back() == "cam.w");
    t.dims = 5;
    CHECK(rocket_names(t) == std::vector<std::string>{"cam.0", "cam.1", "cam.2", "cam.3", "cam.4"});
}

TEST_CASE("Rocket values round to the raw step from the float's exact value") {
    Track q8;
    q8.q = 8;
    CHECK(raw_from_rocket(q8, 2.5f).raw == 640);
    CHECK(raw_from_rocket(q8, 0.1f).raw == 26); // 0.100000001 * 256 = 25.6
    // Exactly half a step (2^-9) rounds away from zero, both ways.
    CHECK(raw_from_rocket(q8, 0.001953125f).raw == 1);
    CHECK(raw_from_rocket(q8, -0.001953125f).raw == -1);
    CHECK(raw_from_rocket(q8, 0.0019531f).raw == 0);
    CHECK(raw_from_rocket(q8, 1e-30f).raw == 0);
    const RawFromRocket hi = raw_from_rocket(q8, 200.0f);
    CHECK(hi.raw == 32767);
    CHECK(hi.clamped);
    CHECK(raw_from_rocket(q8, -128.0f).raw == -32768);
    CHECK_FALSE(raw_from_rocket(q8, -128.0f).clamped);
    CHECK(raw_from_rocket(q8, -128.01f).clamped);
    CHECK(raw_from_rocket(q8, 3e38f).raw == 32767);

    Track angle;
    angle.angle = true;
    CHECK(raw_from_rocket(angle, 90.0f).raw == 16384);
    CHECK(raw_from_rocket(angle, 1.0f).raw == 182); // 65536 / 360 = 182.04
    CHECK(raw_from_rocket(angle, -720.0f).raw == -131072);
    // 45 * 2^-14 degrees is exactly half a binary angle unit: rounds to 1.
    CHECK(raw_from_rocket(angle, 45.0f / 16384.0f).raw == 1);
    CHECK(raw_from_rocket(angle, 6e6f).clamped);
}

TEST_CASE("raw values become the nearest float in real units") {
    Track q8;
    q8.q = 8;
    CHECK(rocket_from_raw(q8, 640) == 2.5f);
    CHECK(rocket_from_raw(q8, -32768) == -128.0f);
    Track angle;
    angle.angle = true;
    CHECK(rocket_from_raw(angle, 16384) == 90.0f);
    CHECK(rocket_from_raw(angle, 1) == static_cast<float>(45.0 / 8192.0));
}

TEST_CASE("Rocket's curve between keys: step, linear, smooth, ramp") {
    RocketTrack r;
    for (std::uint8_t type = 0; type < 4; ++type) {
        r.keys = {{0, 0.0f, type}, {10, 10.0f, 0}};
        CHECK(rocket_value_at(r, -5) == 0.0);
        CHECK(rocket_value_at(r, 12) == 10.0);
        const double expected[4] = {0.0, 5.0, 5.0, 2.5}; // at row 5: t = 0.5
        CHECK(rocket_value_at(r, 5) == expected[type]);
    }
    r.keys = {{0, 0.0f, 2}, {10, 10.0f, 0}};
    CHECK(rocket_value_at(r, 2) == doctest::Approx(10 * (0.04 * (3 - 0.4)))); // 1.04
}

TEST_CASE("set and delete keys keep rows sorted and unique") {
    RocketTrack r;
    set_rocket_key(r, {5, 1.0f, 0});
    set_rocket_key(r, {1, 2.0f, 1});
    set_rocket_key(r, {5, 3.0f, 2});
    REQUIRE(r.keys.size() == 2);
    CHECK(r.keys[0] == RocketKey{1, 2.0f, 1});
    CHECK(r.keys[1] == RocketKey{5, 3.0f, 2});
    CHECK(delete_rocket_key(r, 1));
    CHECK_FALSE(delete_rocket_key(r, 1));
    CHECK(r.keys.size() == 1);
}

TEST_CASE("a Rocket track takes at most kMaxKeysPerTrack keys; one there can still change") {
    RocketTrack r;
    for (int row = 0; row < kMaxKeysPerTrack; ++row)
        REQUIRE(set_rocket_key(r, {row, 1.0f, 0}));
    CHECK_FALSE(set_rocket_key(r, {kMaxKeysPerTrack, 2.0f, 0}));
    CHECK_FALSE(set_rocket_key(r, {-1, 2.0f, 0}));
    CHECK(r.keys.size() == static_cast<std::size_t>(kMaxKeysPerTrack));
    CHECK(set_rocket_key(r, {7, 5.0f, 3}));
    CHECK(r.keys[7] == RocketKey{7, 5.0f, 3});
    CHECK(delete_rocket_key(r, 0));
    CHECK(set_rocket_key(r, {kMaxKeysPerTrack, 2.0f, 0}));
    CHECK(r.keys.back() == RocketKey{kMaxKeysPerTrack, 2.0f, 0});
}

TEST_CASE("key kinds: Rocket linear is the track's rocket= kind") {
    Track t;
    CHECK(interp_of_rocket_type(t, 0) == Interp::step);
    CHECK(interp_of_rocket_type(t, 1) == Interp::auto_clamped);
    CHECK(interp_of_rocket_type(t, 2) == Interp::smooth);
    CHECK(interp_of_rocket_type(t, 3) == Interp::ramp);
    t.rocket = Interp::catmull_rom;
    CHECK(interp_of_rocket_type(t, 1) == Interp::catmull_rom);
    CHECK(rocket_type_of(Interp::step) == 0);
    CHECK(rocket_type_of(Interp::smooth) == 2);
    CHECK(rocket_type_of(Interp::ramp) == 3);
    for (Interp i : {Interp::linear, Interp::hermite, Interp::bezier, Interp::catmull_rom,
                     Interp::tcb, Interp::auto_clamped})
        CHECK(rocket_type_of(i) == 1);
}

TEST_CASE("the rocket= attribute: parsed, written back, checked") {
    const Track t = parse_one("track a q=8 rocket=catmull-rom\n 0 1\n");
    CHECK(t.rocket == Interp::catmull_rom);
    TrackSet set;
    set.tracks.push_back(t);
    const std::string text = write_track_file(set);
    CHECK(text.find("track a dims=1 q=8 interp=linear rocket=catmull-rom\n") != std::string::npos);
    CHECK(parse_one("track a q=8\n 0 1\n").rocket == Interp::auto_clamped);
    const ParsedTracks bad = parse_track_file("track a rocket=bezier\n 0 1\n", "t.tracks");
    REQUIRE(bad.diagnostics.size() == 1);
    CHECK(bad.diagnostics[0].text() ==
          "t.tracks:1:9: error: invalid Rocket kind 'bezier' (expected rocket=linear, "
          "catmull-rom, auto-clamped or tcb)");
}

TEST_CASE("export: keys on rows, per dimension, real units and kinds") {
    const Track t = parse_one("track cam dims=2 q=4 interp=step\n"
                              "  0   1 -2\n"
                              "  30  2.5 3  smooth\n"
                              "  60  0 0   auto-clamped\n"
                              "  90  1 1\n");
    TrackSet set;
    set.tracks.push_back(t);
    const RocketExport e = export_rocket(set, Timeline{});
    REQUIRE(e.tracks.size() == 2);
    CHECK(e.tracks[0].name == "cam.x");
    CHECK(e.tracks[1].name == "cam.y");
    CHECK(e.tracks[0].keys ==
          std::vector<RocketKey>{{0, 1.0f, 0}, {10, 2.5f, 2}, {20, 0.0f, 1}, {30, 1.0f, 0}});
    CHECK(e.tracks[1].keys ==
          std::vector<RocketKey>{{0, -2.0f, 0}, {10, 3.0f, 2}, {20, 0.0f, 1}, {30, 1.0f, 0}});
    CHECK(e.rows == 31);
    CHECK(e.notes.empty());
}

TEST_CASE("export reports lost tangents, keys off the rows and keys sharing a row") {
    const Track t = parse_one("track z q=8 interp=linear after=loop\n"
                              "  0   1   hermite 1 2\n"
                              "  4   2\n"                  // row 1.33: exported at row 1 (frame 3)
                              "  5   2.5\n"                // row 1.67: nearest row 2 (frame 6)
                              "  6   3   bezier 0.5 0.5\n" // row 2 again
                              "  9   3   tcb tension=0.5\n");
    TrackSet set;
    set.tracks.push_back(t);
    const RocketExport e = export_rocket(set, Timeline{});
    REQUIRE(e.tracks.size() == 1);
    CHECK(e.tracks[0].keys ==
          std::vector<RocketKey>{{0, 1.0f, 1}, {1, 2.0f, 1}, {2, 2.5f, 1}, {3, 3.0f, 1}});
    const std::vector<std::string> expected = {
        "track 'z' keys at frames 5 and 6 land on one row 2: only frame 5 is exported",
        "track 'z' keys at frames 4, 5 are not on a row: each exported at the nearest row (frame "
        "4 at row 1, frame 3)",
        "track 'z' hermite/bezier keys at frame 0: their tangents are lost (exported as Rocket "
        "linear)",
        "track 'z' keys at frames 4, 5, 9 export as Rocket linear and come back as auto-clamped "
        "(the track's rocket= kind)",
        "track 'z' tension/continuity/bias of the keys at frame 9 are not in Rocket's data",
        "track 'z' loops; Rocket holds its first and last keys",
    };
    CHECK(e.notes == expected);
}

TEST_CASE("export with several rows a frame puts each key on its own row, not its frame's last") {
    // 250 bpm x 48 rows a beat = 200 rows a second: 4 rows a frame, so rows
    // 40..43 all read back as frame 10; a key at frame 10 is at row 40, and
    // one written as r2000 at row 2000 (frame 500).
    const RocketExport e = export_text("timeline bpm=250 rows_per_beat=48\n"
                                       "track fade q=8 interp=step\n 0 0\n 10 1\n r2000 0.5\n");
    REQUIRE(e.tracks.size() == 1);
    CHECK(e.tracks[0].keys == std::vector<RocketKey>{{0, 0.0f, 0}, {40, 1.0f, 0}, {2000, 0.5f, 0}});
    CHECK(e.notes.empty());
    CHECK(e.rows == 2001);
    // 1000 bpm x 4.5 rows a beat: 1.5 rows a frame. Frame 2 is row 3
    // exactly; frame 1 is row 1.5, and rows 1 and 2 both read back as frame
    // 1 (round(2/3) = round(4/3) = 1): the nearest, halves up, is row 2.
    Timeline t15;
    t15.bpm = {1000, 1};
    t15.rows_per_beat = {9, 2};
    REQUIRE(frames_per_row(t15) == Ratio{2, 3});
    std::int64_t row = -1;
    CHECK(frame_on_row(t15, 2, row));
    CHECK(row == 3);
    CHECK(frame_on_row(t15, 1, row));
    CHECK(row == 2);
    CHECK(row_to_frame(t15, 2) == 1);
}

TEST_CASE("export: keys left out are one note a kind and track, not one a key") {
    // 3000 keys on rows -3000 .. -1 (3 frames a row), then one on row 0.
    std::string text = "track fade q=8 interp=step\n";
    for (int k = 3000; k >= 1; --k)
        text += " " + std::to_string(-3 * k) + " 0\n";
    text += " 0 1\n";
    const RocketExport e = export_text(text);
    REQUIRE(e.tracks.size() == 1);
    CHECK(e.tracks[0].keys == std::vector<RocketKey>{{0, 1.0f, 0}});
    CHECK(e.notes == std::vector<std::string>{"track 'fade' key at frame -9000 is before row 0: "
                                              "not exported (and 2999 more like it)"});
}

TEST_CASE("export leaves out a key past Rocket's last 32-bit row, with a note") {
    // 1000 bpm x 256 rows a beat: 256/3 rows a frame; frame 33554432 is row
    // 2863311530.67, past 2147483646.
    const RocketExport e = export_text("timeline bpm=1000 rows_per_beat=256\n"
                                       "track fade q=8 interp=step\n 0 0\n 33554432 1\n");
    REQUIRE(e.tracks.size() == 1);
    CHECK(e.tracks[0].keys == std::vector<RocketKey>{{0, 0.0f, 0}});
    CHECK(e.rows == 1);
    CHECK(e.notes == std::vector<std::string>{
                         "track 'fade' key at frame 33554432 is at row 2863311531, past Rocket's "
                         "last row 2147483646: not exported"});
}

TEST_CASE("import: the dimensions' rows together are capped at kMaxKeysPerTrack, with a note") {
    // x and y each within the cap, their rows apart: 80000 rows in all.
    Track base = parse_one("track v dims=2 q=8\n 0 0 0\n");
    RocketTrack x{"v.x", {}, ""}, y{"v.y", {}, ""};
    for (std::int64_t row = 0; row < 40000; ++row) {
        x.keys.push_back({2 * row, 1.0f, 0});
        y.keys.push_back({2 * row + 1, 1.0f, 0});
    }
    const RocketTrack* comps[2] = {&x, &y};
    const RocketImport imp = track_from_rocket(base, comps, Timeline{});
    CHECK(imp.track.keys.size() == static_cast<std::size_t>(kMaxKeysPerTrack));
    CHECK(imp.notes == std::vector<std::string>{"track 'v' has keys on 80000 rows, more than the "
                                                "65536 a track takes: rows from 65536 on left "
                                                "out"});
}

TEST_CASE("a key at the frame limit exports to the last row within it, and reads back") {
    // 33554432 / 3 frames a row = row 11184810.67; the nearest, 11184811, is
    // frame 33554433, past the limit.
    const Track t = parse_one("track z q=8\n  0 1\n  33554432 2\n");
    TrackSet set;
    set.tracks.push_back(t);
    const RocketExport e = export_rocket(set, Timeline{});
    REQUIRE(e.tracks.size() == 1);
    CHECK(e.tracks[0].keys == std::vector<RocketKey>{{0, 1.0f, 1}, {11184810, 2.0f, 1}});
    CHECK(e.notes == std::vector<std::string>{
                         "track 'z' key at frame 33554432 is not on a row: exported at the "
                         "nearest row (frame 33554432 at row 11184810, frame 33554430)",
                         "track 'z' keys at frames 0, 33554432 export as Rocket linear and come "
                         "back as auto-clamped (the track's rocket= kind)"});
    const RocketTrack back{"z", e.tracks[0].keys, ""};
    const RocketTrack* comps[1] = {&back};
    const RocketImport imp = track_from_rocket(t, comps, Timeline{});
    CHECK(imp.notes.empty());
    REQUIRE(imp.track.keys.size() == 2);
    CHECK(imp.track.keys[1].frame == 33554430);
}

TEST_CASE("import: Rocket keys replace a track's keys, other dimensions fill in") {
    const Track base = parse_one("track cam dims=2 q=4 rocket=catmull-rom\n"
                                 "  0   1 -2\n"
                                 "  60  5 4\n");
    RocketTrack x{"cam.x", {{0, 1.0f, 1}, {10, 3.0f, 2}, {20, 5.0f, 0}}, ""};
    RocketTrack y{"cam.y", {{0, -2.0f, 1}, {20, 4.0f, 0}}, ""};
    const RocketTrack* comps[2] = {&x, &y};
    const RocketImport imp = track_from_rocket(base, comps, Timeline{});
    CHECK(imp.replaced);
    CHECK(imp.notes ==
          std::vector<std::string>{}); // y has no key at row 10: its own curve, 1.0 there
    const Track& t = imp.track;
    REQUIRE(t.keys.size() == 3);
    CHECK(t.keys[0].frame == 0);
    CHECK(t.keys[0].interp == Interp::catmull_rom);
    CHECK(t.keys[0].value[0] == 16);
    CHECK(t.keys[0].value[1] == -32);
    CHECK(t.keys[1].frame == 30);
    CHECK(t.keys[1].interp == Interp::smooth);
    CHECK(t.keys[1].value[0] == 48);
    CHECK(t.keys[1].value[1] == 16); // y at row 10 on its line from -2 to 4: 1.0
    CHECK(t.keys[2].frame == 60);
    CHECK(t.keys[2].interp == Interp::step);
    CHECK(t.keys[2].value[1] == 64);
    CHECK(t.q == 4);
    CHECK(t.rocket == Interp::catmull_rom);
}

TEST_CASE("import: a dimension without editor keys keeps the file's values") {
    const Track base = parse_one("track cam dims=2 q=0 interp=linear\n"
                                 "  0   0 100\n"
                                 "  60  0 160\n");
    RocketTrack x{"cam.x", {{10, 7.0f, 0}}, ""};
    const RocketTrack* comps[2] = {&x, nullptr};
    const RocketImport imp = track_from_rocket(base, comps, Timeline{});
    REQUIRE(imp.track.keys.size() == 1);
    CHECK(imp.track.keys[0].frame == 30);
    CHECK(imp.track.keys[0].value[0] == 7);
    CHECK(imp.track.keys[0].value[1] == 130); // the file's line at frame 30
    const RocketTrack* none[2] = {nullptr, nullptr};
    const RocketImport kept = track_from_rocket(base, none, Timeline{});
    CHECK_FALSE(kept.replaced);
    CHECK(same_definition(kept.track, base));
}

TEST_CASE("import reports clamped values, rows sharing a frame and differing types") {
    Track base = parse_one("track v dims=2 q=8\n 0 0 0\n");
    RocketTrack x{"v.x", {{0, 300.0f, 0}, {1, 1.0f, 0}, {2, 2.0f, 0}}, ""};
    RocketTrack y{"v.y", {{0, 0.0f, 2}}, ""};
    const RocketTrack* comps[2] = {&x, &y};
    const Timeline fast{
        50, {125, 1}, {32, 1}}; // rows 1 and 2: frames 1 and 2; row 0 and 1: 0 and 1
    const RocketImport imp = track_from_rocket(base, comps, fast);
    CHECK(has_note(imp.notes, "track 'v' row 0: value 300 in 'v.x' out of range (-128 .. "
                              "127.996), clamped to 127.996"));
    CHECK(has_note(imp.notes, "track 'v' row 0: 'v.y' has key type 2, another dimension 0; "
                              "using 0"));
    const Timeline faster{50, {250, 1}, {32, 1}}; // 0.375 frames a row: rows 0, 1 -> frames 0, 0
    const RocketImport imp2 = track_from_rocket(base, comps, faster);
    CHECK(has_note(imp2.notes, "track 'v' rows 0 and 1 land on one frame 0: row 1 left out"));
    CHECK(imp2.track.keys.size() == 2); // rows 0 and 2 (frame 1)
}

TEST_CASE("import: a note that repeats for every key is said once, with how many more") {
    // An editor can send thousands of keys past the frame limit or the Q
    // format's range: one note of each kind, not thousands.
    Track base = parse_one("track v q=8\n 0 0\n");
    RocketTrack v{"v", {{0, 1.0f, 0}}, ""};
    for (std::int64_t row = 20000000; row < 20000100; ++row) // frames 60000000..: past the limit
        v.keys.push_back({row, 1.0f, 0});
    for (std::int64_t row = 1; row <= 50; ++row)
        v.keys.push_back({row, 1000.0f, 0});
    std::sort(v.keys.begin(), v.keys.end(),
              [](const RocketKey& a, const RocketKey& b) { return a.row < b.row; });
    const RocketTrack* comps[1] = {&v};
    const RocketImport imp = track_from_rocket(base, comps, Timeline{});
    CHECK(imp.notes ==
          std::vector<std::string>{
              "track 'v' row 20000000 is frame 60000000, beyond the frame limit 33554432: key "
              "left out (and 99 more like it)",
              "track 'v' row 1: value 1000 in 'v' out of range (-128 .. 127.996), clamped to "
              "127.996 (and 49 more like it)"});
    CHECK(imp.track.keys.size() == 51);
    // Only keys past the limit: the track keeps its own, and says so.
    v.keys.erase(v.keys.begin(), v.keys.begin() + 51);
    const RocketImport none = track_from_rocket(base, comps, Timeline{});
    CHECK(none.notes == std::vector<std::string>{
                            "track 'v' row 20000000 is frame 60000000, beyond the frame limit "
                            "33554432: key left out (and 99 more like it)",
                            "track 'v' has no Rocket key knot can use: it keeps its own keys"});
    CHECK_FALSE(none.replaced);
    CHECK(same_definition(none.track, base));
}

TEST_CASE("import: an error names where its Rocket track was read") {
    const ParsedTracks p = parse_track_file("track turn angle\n"
                                            "  0   0\n",
                                            "known.tracks");
    REQUIRE(p.ok());
    // Three quarters of a turn between two keys: more than an angle
    // segment may span.
    const std::vector<RocketTrack> r = {
        {"turn", {{0, 0.0f, 1}, {10, 270.0f, 1}}, "in/sync_turn.track"}};
    const std::string error = "track 'turn' key 0: angle segment to the next key spans 270 "
                              "degrees in dimension 1 (expected a span within -180 .. 179.995 "
                              "degrees; add a key in between)";
    const RocketImportSet s = import_rocket(p.set, r, Timeline{});
    CHECK(s.errors == std::vector<std::string>{"in/sync_turn.track: error: " + error});
    // An editor's track has no origin.
    const std::vector<RocketTrack> live = {{"turn", r[0].keys, ""}};
    CHECK(import_rocket(p.set, live, Timeline{}).errors ==
          std::vector<std::string>{"error: " + error});
}

TEST_CASE("round trip tracks -> Rocket -> tracks: same values at every row, both modes") {
    const ParsedTracks p =
        parse_track_file("track a dims=3 q=8 interp=smooth rocket=catmull-rom\n"
                         "  0   1 2 3\n"
                         "  30  -4 5.5 0.25  catmull-rom\n"
                         "  90  10 0 -1  step\n"
                         "  120 0 0 0  ramp\n"
                         "  150 1 1 1  catmull-rom\n"
                         "  180 -2 3 0.5\n"
                         "track turn dims=1 angle shortest interp=linear rocket=linear\n"
                         "  0   10\n"
                         "  60  350\n"
                         "  96  90  smooth\n",
                         "rt.tracks");
    REQUIRE(p.ok());
    const RocketExport e = export_rocket(p.set, Timeline{});
    CHECK(e.notes.empty());
    const RocketImportSet back = import_rocket(p.set, e.tracks, Timeline{});
    CHECK(back.errors.empty());
    CHECK(back.notes.empty());
    REQUIRE(back.set.tracks.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        const Track& a = p.set.tracks[i];
        const Track& b = back.set.tracks[i];
        CHECK(b.name == a.name);
        for (std::int64_t row = -2; row <= 60; ++row)
            for (EvalMode m : {EvalMode::spline, EvalMode::linear}) {
                const Frame f = static_cast<Frame>(row_to_frame(Timeline{}, row));
                CHECK(sample(a, f, m) == sample(b, f, m));
            }
    }
    // shortest: 350 degrees is exported as about -10, the angle the track really has
    // (raw -1820: -81900 / 8192 degrees, exact in a float).
    CHECK(e.tracks[3].keys[1].value == -9.99755859375f);
}

TEST_CASE("import: Rocket tracks the demo does not read are left out, one note per group") {
    const ParsedTracks p = parse_track_file("track fade q=8 interp=linear\n"
                                            "  0   0\n"
                                            "  30  1\n"
                                            "track pos q=8 interp=linear\n"
                                            "  0   5\n",
                                            "known.tracks");
    REQUIRE(p.ok());
    const std::vector<RocketTrack> r = {{"fade", {{0, 0.5f, 0}, {4, 1.0f, 0}}, "a.rocket:3"},
                                        {"pos.x", {{0, 1.0f, 1}}, "a.rocket:5"},
                                        {"pos.y", {{0, 2.0f, 1}}, "sync_pos.y.track"},
                                        {"lone.y", {{0, 3.0f, 0}}, ""},
                                        {"cam.x", {{0, 1.0f, 0}}, ""},
                                        {"cam.y", {{0, 1.0f, 0}}, ""},
                                        {"bad:name", {{0, 1.0f, 0}}, ""}};
    const RocketImportSet s = import_rocket(p.set, r, Timeline{});
    // Only the known tracks come out: fade with the editor's keys (row 4 is
    // frame 12), pos with its own (no Rocket track is named "pos").
    REQUIRE(s.set.tracks.size() == 2);
    CHECK(s.set.tracks[0].name == "fade");
    REQUIRE(s.set.tracks[0].keys.size() == 2);
    CHECK(s.set.tracks[0].keys[1].frame == 12);
    CHECK(s.set.tracks[1].name == "pos");
    CHECK(same_definition(s.set.tracks[1], p.set.tracks[1]));
    // pos.x and pos.y would be a 2D "pos", which is 1D here.
    // The error names where both were read.
    CHECK(s.errors == std::vector<std::string>{"a.rocket:5, sync_pos.y.track: error: Rocket "
                                               "tracks of 'pos' do not match its dimensions "
                                               "(expected 1)"});
    CHECK(has_note(s.notes, "Rocket track 'lone.y' left out: the demo has no track of that name"));
    CHECK(has_note(s.notes, "Rocket tracks of 'cam' left out: the demo has no track of that name"));
    CHECK(
        has_note(s.notes, "Rocket track 'bad:name' left out: the demo has no track of that name"));
    CHECK(s.notes.size() == 4); // and "1 track with no keys in the Rocket data kept its own keys"
    CHECK(has_note(s.notes, "1 track with no keys in the Rocket data kept its own keys"));
}

TEST_CASE("import: many Rocket tracks the demo lacks: the first eight named, then a count") {
    const ParsedTracks p = parse_track_file("track fade q=8\n 0 1\n", "known.tracks");
    REQUIRE(p.ok());
    std::vector<RocketTrack> r;
    for (int i = 0; i < 20000; ++i) // and 10000 of them grouped: c0.x with c0.y, ...
        r.push_back({(i < 10000 ? "t" + std::to_string(i)
                                : "c" + std::to_string(i / 2) + (i % 2 ? ".y" : ".x")),
                     {{0, 1.0f, 0}},
                     ""});
    const RocketImportSet s = import_rocket(p.set, r, Timeline{});
    CHECK(s.errors.empty());
    REQUIRE(s.notes.size() == 10);
    CHECK(s.notes[0] == "1 track with no keys in the Rocket data kept its own keys");
    for (int i = 0; i < 8; ++i)
        CHECK(s.notes[static_cast<std::size_t>(i) + 1] ==
              "Rocket track 't" + std::to_string(i) +
                  "' left out: the demo has no track of that name");
    CHECK(s.notes[9] ==
          "and 14992 more Rocket tracks left out: the demo has no tracks of those names");
}

TEST_CASE(".track file names: PREFIX_NAME.track with -XX escapes") {
    CHECK(rocket_track_file_name("sync", "cam.pos.x") == "sync_cam.pos.x.track");
    CHECK(rocket_track_file_name("sync", "a-b:c d") == "sync_a-2Db-3Ac-20d.track");
    CHECK(rocket_track_file_name("data/sync", "x") == "data/sync_x.track");
    CHECK(rocket_track_file_name("s", "\xC3\xA9") == "s_-C3-A9.track");
    std::string name, why;
    CHECK(rocket_track_name_of_file("sync_a-2Db-3Ac-20d.track", "sync", name, why));
    CHECK(name == "a-b:c d");
    CHECK_FALSE(rocket_track_name_of_file("other_a.track", "sync", name, why));
    CHECK(why == "not named sync_NAME.track");
    CHECK_FALSE(rocket_track_name_of_file("sync_a-2.track", "sync", name, why));
    CHECK(why == "bad escape in the name at byte 7 (expected '-' and two upper-case hex digits)");
}

TEST_CASE(".track file names in folders: a prefix's folders are matched against the path's") {
    struct Case {
        const char* path;
        const char* prefix;
        const char* name; // nullptr: not such a file
    };
    // What export writes for --prefix data/sync reads back with the same prefix.
    const Case cases[] = {{"out/data/sync_cam.x.track", "data/sync", "cam.x"},
                          {"/abs/out/sync_a-3Ab.track", "sync", "a:b"},
                          {"data/sync_x.track", "data/sync", "x"},
                          {"out/other/sync_x.track", "data/sync", nullptr},
                          {"sync_x.track", "data/sync", nullptr},
                          {"/sync_x.track", "data/sync", nullptr},
                          {"out/", "sync", nullptr}};
    for (const Case& c : cases) {
        CAPTURE(c.path);
        std::string name, why;
        const bool ok = rocket_track_name_of_file(c.path, c.prefix, name, why);
        CHECK(ok == (c.name != nullptr));
        CHECK((ok ? name : why) ==
              (ok ? std::string(c.name) : "not named " + std::string(c.prefix) + "_NAME.track"));
    }
}

TEST_CASE(".track paths that would leave their folder") {
    CHECK(stays_inside_folder("sync_fade.track"));
    CHECK(stays_inside_folder("data/sync_fade.track"));
    CHECK(stays_inside_folder("a/../sync_fade.track"));
    CHECK(stays_inside_folder("./sync_..x.track")); // ".." inside a name is no component
    CHECK(stays_inside_folder("sync_a-3Ab.track"));
    CHECK_FALSE(stays_inside_folder("../x_fade.track"));
    CHECK_FALSE(stays_inside_folder("a/../../x_fade.track"));
    CHECK(stays_inside_folder("sync_../../x.track")); // sync_.. is a folder: DIR/x.track
    CHECK_FALSE(stays_inside_folder("/tmp/x_fade.track"));
    CHECK_FALSE(stays_inside_folder(""));
    CHECK(rocket_track_file_name("sync_", "../../x") == "sync__../../x.track");
    CHECK_FALSE(stays_inside_folder(rocket_track_file_name("s", "/../../x")));
    CHECK(stays_inside_folder(rocket_track_file_name("s", "a:..")));
}

TEST_CASE(".track bytes: little-endian count, then row, float, type per key") {
    const RocketTrack t{"x", {{0, 1.0f, 0}, {258, -2.5f, 3}}, ""};
    const std::vector<std::uint8_t> expected = {
        2, 0, 0, 0,                            // count
        0, 0, 0, 0, 0x00, 0x00, 0x80, 0x3F, 0, // row 0, 1.0f, step
        2, 1, 0, 0, 0x00, 0x00, 0x20, 0xC0, 3, // row 258, -2.5f, ramp
    };
    CHECK(write_rocket_track(t) == expected);
    RocketTrack back;
    std::string why;
    REQUIRE(read_rocket_track(expected, back, why));
    CHECK(back.keys == t.keys);
}

TEST_CASE(".track errors: truncated, oversized, too many keys, rows out of order") {
    RocketTrack t;
    std::string why;
    const auto fails = [&](std::vector<std::uint8_t> b) {
        const bool ok = read_rocket_track(b, t, why);
        CHECK(t.keys.empty());
        return !ok;
    };
    CHECK(fails({1, 0}));
    CHECK(why == "truncated: 2 bytes (expected at least the 4-byte key count)");
    CHECK(fails({1, 0, 0, 0, 0, 0, 0, 0, 0}));
    CHECK(why == "truncated: 9 bytes for 1 keys (expected 13)");
    CHECK(fails({0, 0, 0, 0, 7}));
    CHECK(why == "oversized: 5 bytes for 0 keys (expected 4)");
    CHECK(fails({1, 0, 1, 0}));
    CHECK(why == "key count 65537 (expected 0 .. 65536)");
    CHECK(fails({0xFF, 0xFF, 0xFF, 0xFF}));
    CHECK(why == "key count -1 (expected 0 .. 65536)");
    CHECK(fails({2, 0, 0, 0, 5, 0, 0, 0, 0, 0, 0, 0, 0, 5, 0, 0, 0, 0, 0, 0, 0, 0}));
    CHECK(why == "key 1 (byte 13): row 5 out of order (expected a row after 5)");
    CHECK(fails({1, 0, 0, 0, 0, 0, 0, 0x80, 0, 0, 0, 0, 0}));
    CHECK(why == "key 0 (byte 4): row -2147483648 out of order (expected a row >= 0)");
    CHECK(fails({1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4}));
    CHECK(why == "key 0 (byte 4): key type 4 (expected 0 .. 3)");
    CHECK(fails({1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0x80, 0x7F, 0}));
    CHECK(why == "key 0 (byte 4): value is not a finite number");
    std::vector<std::uint8_t> ok = {0, 0, 0, 0};
    CHECK(read_rocket_track(ok, t, why));
}
