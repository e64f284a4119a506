// Orientation tracks in the track file: both key forms, `long`, the written
// form read back to identical quaternions, and every error with its column.
#include "splines/orientation.hpp"
#include "splines/track_file.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace knot;

namespace {

std::vector<std::string> errors(std::string_view text) {
    std::vector<std::string> out;
    for (const Diagnostic& d : parse_track_file(text, "o.tracks").diagnostics)
        out.push_back(d.text());
    return out;
}

const char* const kTumble = R"(track tumble orientation interp=catmull-rom after=loop
  0     0 0 0
  50    90 -30.5 10
  120   axis 1 1 0 120    tcb tension=0.25
  200   axis 0 0 -2 45 long
  260   0 0 0
)";

} // namespace

TEST_CASE("an orientation track reads both key forms into Q14 quaternions") {
    const ParsedTracks p = parse_track_file(kTumble, "o.tracks");
    for (const Diagnostic& d : p.diagnostics)
        CAPTURE(d.text());
    REQUIRE(p.ok());
    const Track& t = p.set.tracks[0];
    CHECK(t.orientation);
    CHECK(t.dims == 4);
    CHECK(t.q == 14);
    CHECK(t.keys[1].form == KeyForm::euler);
    CHECK(t.keys[1].value[0] == 16384); // yaw 90 degrees
    CHECK(t.keys[1].value[1] == -5552); // -30.5 degrees = -5552.36 binary units
    CHECK(t.keys[2].form == KeyForm::axis_angle);
    CHECK(t.keys[2].value[0] == 16384); // axis x 1 in Q14
    CHECK(t.keys[2].value[3] == 21845); // 120 degrees = 21845.33
    CHECK(t.keys[2].interp == Interp::tcb);
    CHECK(t.keys[2].tcb.tension == 1024);
    CHECK(t.keys[3].long_way);
    // No rotation: the identity.
    CHECK(t.resolved[0] == TrackValue{16384, 0, 0, 0});
    // 120 degrees about (1,1,0)/sqrt 2: w = cos 60 = 0.5, x = y = sin 60 / sqrt 2 = 0.61237.
    CHECK(std::abs(t.resolved[2][0]) == 8192);
    CHECK(std::abs(t.resolved[2][1]) == 10033); // 16384 * 0.612372 = 10033.1
    CHECK(t.resolved[2][1] == t.resolved[2][2]);
    CHECK(t.resolved[2][3] == 0);
}

TEST_CASE(
    "an orientation track is written back the way it was written and reads back identically") {
    const ParsedTracks p = parse_track_file(kTumble, "o.tracks");
    REQUIRE(p.ok());
    const std::string text = write_track_file(p.set);
    CHECK(text == "# knot track file (format: docs/tracks.md)\n"
                  "\n"
                  "track tumble dims=4 orientation interp=catmull-rom after=loop\n"
                  "  0 0 0 0\n"
                  "  50 90 -30.5 10\n"
                  "  120 axis 1 1 0 120 tcb tension=0.25\n"
                  "  200 axis 0 0 -2 45 long\n"
                  "  260 0 0 0\n");
    const ParsedTracks back = parse_track_file(text, "written.tracks");
    REQUIRE(back.ok());
    CHECK(same_definition(p.set.tracks[0], back.set.tracks[0]));
    CHECK(back.set.tracks[0].resolved == p.set.tracks[0].resolved);
}

TEST_CASE("orientation errors name the line and column") {
    CHECK(errors("track o orientation\n  0 1 2 x\n") ==
          std::vector<std::string>{"o.tracks:2:9: error: malformed number 'x' (expected 3 angles "
                                   "in degrees: yaw pitch roll, or 'axis X Y Z ANGLE')"});
    CHECK(errors("track o orientation\n  0 1 2\n") ==
          std::vector<std::string>{"o.tracks:2:8: error: orientation key has 2 numbers (expected 3 "
                                   "angles in degrees: yaw pitch roll, or 'axis X Y Z ANGLE')"});
    CHECK(
        errors("track o orientation\n  0 axis 1 0 0\n") ==
        std::vector<std::string>{"o.tracks:2:15: error: orientation key has 3 numbers (expected 4 "
                                 "numbers after 'axis': the axis X Y Z and the angle in degrees)"});
    CHECK(errors("track o orientation\n  0 axis 0 0 0 90\n") ==
          std::vector<std::string>{"o.tracks:2:10: error: zero axis (expected an axis with a "
                                   "non-zero component)"});
    CHECK(
        errors("track o orientation\n  0 axis 0 1 0 400\n") ==
        std::vector<std::string>{"o.tracks:2:16: error: angle '400' out of range (expected -360 .. "
                                 "360 degrees)"});
    CHECK(
        errors("track o orientation\n  0 10 -361 0\n") ==
        std::vector<std::string>{"o.tracks:2:8: error: angle '-361' out of range (expected -360 .. "
                                 "360 degrees)"});
    CHECK(errors("track o orientation q=8\n  0 0 0 0\n") ==
          std::vector<std::string>{
              "o.tracks:1:21: error: an orientation track has no Q format "
              "(expected either q=N or orientation (always the Q14 quaternion))"});
    CHECK(
        errors("track o orientation dims=3\n  0 0 0 0\n") ==
        std::vector<std::string>{"o.tracks:1:21: error: an orientation track has dims=4 (expected "
                                 "no dims= or dims=4 with orientation)"});
    CHECK(errors("track o orientation\n  0 0 0 0 smooth\n") ==
          std::vector<std::string>{"o.tracks:2:11: error: interpolation 'smooth' on an orientation "
                                   "track (expected step, linear, catmull-rom or tcb)"});
    CHECK(errors("track o orientation interp=bezier\n  0 0 0 0\n") ==
          std::vector<std::string>{"o.tracks:1:21: error: interpolation 'bezier' on an orientation "
                                   "track (expected interp=step, linear, catmull-rom or tcb)"});
    CHECK(errors("track o dims=1\n  0 5 long\n") ==
          std::vector<std::string>{
              "o.tracks:2:7: error: unknown interpolation 'long' (expected step, "
              "linear, smooth, hermite, bezier, catmull-rom, tcb, auto-clamped or ramp)"});
}
