// The timeline: beats and rows to frames exactly, the `timeline` line, key
// times in four units (kept when written back), and off-grid times refused.
#include "splines/timeline.hpp"
#include "splines/track_file.hpp"

#include <doctest/doctest.h>

#include <string>
#include <utility>
#include <vector>

using namespace knot;

namespace {

Timeline timeline(Ratio bpm, Ratio rows_per_beat) {
    Timeline tl;
    tl.bpm = bpm;
    tl.rows_per_beat = rows_per_beat;
    return tl;
}

std::string first_error(const std::string& text) {
    const ParsedTracks p = parse_track_file(text, "demo.tracks");
    return p.diagnostics.empty() ? "" : p.diagnostics.front().text();
}

// Each text's first error is exactly the one given.
void check_first_errors(const std::vector<std::pair<std::string, std::string>>& cases) {
    for (const auto& c : cases) {
        CAPTURE(c.first);
        CHECK(first_error(c.first) == c.second);
    }
}

} // namespace

TEST_CASE("the default timeline: 125 bpm, 8 rows a beat, 24 frames a beat, 3 a row") {
    const Timeline tl;
    CHECK(frames_per_beat(tl) == Ratio{24, 1});
    CHECK(frames_per_row(tl) == Ratio{3, 1});
    CHECK(row_to_frame(tl, 96) == 288);
    CHECK(row_to_frame(tl, -2) == -6);
    CHECK(frame_to_row(tl, 288) == 96);
    CHECK(frame_to_row(tl, 290) == 96);
    CHECK(frame_to_row(tl, 291) == 97);
    CHECK(frame_to_row(tl, -1) == -1);
    CHECK(frame_to_beat(tl, 36) == Ratio{3, 2});
    CHECK(frame_to_beat(tl, -48) == Ratio{-2, 1});
}

TEST_CASE("fractional bpm and rows per beat convert exactly, rounding rows half up") {
    // 127.5 bpm, 4 rows a beat: 8.5 rows a second, a row is 50 / 8.5 = 100/17 frames.
    const Timeline a = timeline({255, 2}, {4, 1});
    CHECK(frames_per_beat(a) == Ratio{400, 17});
    CHECK(frames_per_row(a) == Ratio{100, 17});
    CHECK(row_to_frame(a, 1) == 6);    // 5.88
    CHECK(row_to_frame(a, 3) == 18);   // 17.65
    CHECK(row_to_frame(a, 17) == 100); // exactly
    CHECK(row_to_frame(a, 25) == 147); // 147.06
    // 100 bpm, 4 rows a beat: a row is 7.5 frames; halves go up.
    const Timeline b = timeline({100, 1}, {4, 1});
    CHECK(row_to_frame(b, 1) == 8);
    CHECK(row_to_frame(b, 2) == 15);
    CHECK(row_to_frame(b, -1) == -7); // -7.5 -> -7
    CHECK(frame_to_row(b, 7) == 0);
    CHECK(frame_to_row(b, 8) == 1);
    // 140.625 bpm, 1.5 rows a beat: 3.515625 rows a second, a row 50 / 3.515625 = 14.2222 frames.
    const Timeline c = timeline({1125, 8}, {3, 2});
    CHECK(frames_per_row(c) == Ratio{128, 9});
    CHECK(row_to_frame(c, 9) == 128);
    CHECK(row_to_frame(c, 1000) == 14222); // 14222.2
}

TEST_CASE("frame_to_row is the last row at or before the frame, on any timeline") {
    const Timeline tls[] = {Timeline{},
                            timeline({255, 2}, {4, 1}),
                            timeline({100, 1}, {4, 1}),
                            timeline({1125, 8}, {3, 2}),
                            timeline({1000, 1}, {256, 1}),
                            timeline({1, 1}, {1, 1000})};
    for (const Timeline& tl : tls)
        for (std::int64_t f = -500; f <= 5000; f += 7) {
            const std::int64_t r = frame_to_row(tl, f);
            CHECK(row_to_frame(tl, r) <= f);
            CHECK(row_to_frame(tl, r + 1) > f);
        }
}

TEST_CASE("key times in frames, seconds, beats and rows") {
    const ParsedTracks p =
        parse_track_file("track a\n b12 1\n r100 2\n 7s 3\n 400 4\n b-1 0\n", "demo.tracks");
    REQUIRE_FALSE(p.ok()); // b-1 is before 400
    const ParsedTracks q =
        parse_track_file("track a\n b-1 0\n b12 1\n r100 2\n 7s 3\n 400 4\n b20.5 5\n", "d.tracks");
    REQUIRE(q.ok());
    const Track& t = q.set.tracks[0];
    const Frame frames[] = {-24, 288, 300, 350, 400, 492};
    const TimeUnit units[] = {TimeUnit::beats,   TimeUnit::beats,  TimeUnit::rows,
                              TimeUnit::seconds, TimeUnit::frames, TimeUnit::beats};
    REQUIRE(t.keys.size() == 6);
    for (std::size_t i = 0; i < 6; ++i) {
        CHECK(t.keys[i].frame == frames[i]);
        CHECK(t.keys[i].unit == units[i]);
    }
    CHECK(q.set.timeline == Timeline{});
}

TEST_CASE("a timeline line moves beats and rows") {
    const ParsedTracks p = parse_track_file(
        "# music\ntimeline fps=50 bpm=127.5 rows_per_beat=4\ntrack a\n 0 0\n r34 1\n b17 2\n",
        "d.tracks");
    REQUIRE(p.ok());
    CHECK(p.set.timeline == timeline({255, 2}, {4, 1}));
    CHECK(p.set.tracks[0].keys[1].frame == 200); // 34 rows of 100/17 frames
    CHECK(p.set.tracks[0].keys[2].frame == 400); // 17 beats of 400/17 frames
}

TEST_CASE("written back, every key keeps its unit, and the timeline its line") {
    const std::string text = "timeline fps=50 bpm=127.5 rows_per_beat=4\n"
                             "track a\n b-17 0\n r34 2\n 7s 3\n b17 1\n 401 4\n b34 5\n";
    const ParsedTracks p = parse_track_file(text, "d.tracks");
    REQUIRE(p.ok());
    const std::string written = write_track_file(p.set);
    CHECK(written == "# knot track file (format: docs/tracks.md)\n"
                     "timeline fps=50 bpm=127.5 rows_per_beat=4\n"
                     "\ntrack a dims=1 q=0 interp=linear\n"
                     "  b-17 0\n  r34 2\n  7s 3\n  b17 1\n  401 4\n  b34 5\n");
    const ParsedTracks back = parse_track_file(written, "w.tracks");
    REQUIRE(back.ok());
    CHECK(write_track_file(back.set) == written);
    // The default timeline is not written; a key whose unit cannot hold its
    // frame exactly falls back to frames.
    TrackSet set = back.set;
    set.timeline = Timeline{};
    CHECK(write_track_file(set).find("timeline") == std::string::npos);
    CHECK(format_time(401, TimeUnit::beats, Timeline{}) == "401");
    CHECK(format_time(36, TimeUnit::beats, Timeline{}) == "b1.5");
    CHECK(format_time(37, TimeUnit::rows, Timeline{}) == "37");
    CHECK(format_time(1, TimeUnit::seconds, Timeline{}) == "0.02s");
}

TEST_CASE("a time off the frame grid names the two nearest frames") {
    check_first_errors({
        {"track a\n 0 0\n b0.1 1\n",
         "demo.tracks:3:2: error: time 'b0.1' is not a whole frame: it falls between frames 2 and "
         "3 at 125 bpm, 8 rows a beat (expected a time on a whole frame at 50 frames per second)"},
        {"timeline bpm=127.5 rows_per_beat=4\ntrack a\n r0 0\n r1 1\n",
         "demo.tracks:4:2: error: time 'r1' is not a whole frame: it falls between frames 5 and "
         "6 at 127.5 bpm, 4 rows a beat (expected a time on a whole frame at 50 frames per "
         "second)"},
        {"track a\n -0.03s 0\n",
         "demo.tracks:2:2: error: time '-0.03s' is not a whole frame: it falls between frames -2 "
         "and -1 (expected a time on a whole frame at 50 frames per second)"},
        {"track a\n r1.5 0\n",
         "demo.tracks:2:2: error: malformed time 'r1.5' (expected a frame like 150, seconds like "
         "3.5s, beats like b12.5 or rows like r96)"},
        {"track a\n b99999999 0\n",
         "demo.tracks:2:2: error: key frame 2399999976 out of range (expected a frame within "
         "-33554432 .. 33554432)"},
    });
}

TEST_CASE("bad timeline lines") {
    check_first_errors({
        {"timeline fps=60\ntrack a\n 0 0\n",
         "demo.tracks:1:10: error: fps '60' is not supported: knot's demo runs at 50 frames per "
         "second (expected fps=50)"},
        {"timeline bpm=0\ntrack a\n 0 0\n",
         "demo.tracks:1:10: error: invalid bpm '0' (expected a bpm of 1 .. 1000 with at most 3 "
         "decimals, like bpm=127.5)"},
        {"timeline swing=2\ntrack a\n 0 0\n",
         "demo.tracks:1:10: error: unknown timeline attribute 'swing=2' (expected fps=50, bpm=X "
         "or rows_per_beat=X)"},
        {"timeline bpm=120 bpm=121\ntrack a\n 0 0\n",
         "demo.tracks:1:18: error: duplicate attribute 'bpm' (expected each attribute once)"},
        {"track a\n 0 0\ntimeline bpm=120\n",
         "demo.tracks:3:1: error: timeline line after a track (expected one timeline line, before "
         "the first track)"},
        {"timeline\ntimeline bpm=120\ntrack a\n 0 0\n",
         "demo.tracks:2:1: error: second timeline line (the first is on line 1) (expected one "
         "timeline line, before the first track)"},
    });
    CHECK(first_error("timeline bpm=120.1234\ntrack a\n 0 0\n").find("invalid bpm '120.1234'") !=
          std::string::npos);
    CHECK(first_error("timeline rows_per_beat=0\ntrack a\n 0 0\n")
              .find("invalid rows_per_beat '0' (expected 0.001 .. 256") != std::string::npos);
}
