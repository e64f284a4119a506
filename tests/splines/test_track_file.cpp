// The track file: exact decimal conversion, a full example, the error table
// (each malformed file with the exact diagnostics it must print), schemas,
// the write/parse round trip and robustness against garbage.
#include "splines/decimal.hpp"
#include "splines/track_file.hpp"

#include "test_track_util.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace knot;

namespace {

std::vector<std::string> errors(std::string_view text,
                                const std::vector<TrackSpec>* schema = nullptr) {
    std::vector<std::string> out;
    for (const Diagnostic& d : parse_track_file(text, "demo.tracks", schema).diagnostics)
        out.push_back(d.text());
    return out;
}

const char* const kExample = R"(# zoom between 2 and 4, as in the article
track camera.zoom dims=1 q=8 interp=catmull-rom
  0      2.0
  3s     4.0          # seconds: frame 150
  250    3.5    smooth
  400    2.5

track camera.pos dims=3 q=4 interp=tcb after=loop
  0      0 0 -100
  100    40 10 -60    tension=0.5
  200    0 20 -40     bias=-0.25 continuity=0
  300    0 0 -100

track cube.spin dims=2 angle shortest interp=auto-clamped
  0      0     0
  50     170   90
  100    340   180
  150    150   270    # shortest: 510 degrees
  200    330   360    hermite 10 20 0 0

track fade q=12 before=loop
  0      0      step
  25     0.5    bezier 0.25 -0.125
  75     1
)";

} // namespace

TEST_CASE("decimals convert to raw exactly, rounding halves away from zero") {
    const DecimalScale q8{256, 1}, q0{1, 1}, deg{8192, 45};
    CHECK(parse_decimal("2.5", q8).raw == 640);
    CHECK(parse_decimal("2.5", q0).raw == 3);
    CHECK(parse_decimal("-2.5", q0).raw == -3);
    CHECK(parse_decimal("2.4999999999", q0).raw == 2);
    CHECK(parse_decimal("0.001953125", q8).raw == 1); // exactly half a step
    CHECK(parse_decimal("0.0019531", q8).raw == 0);   // just below
    CHECK(parse_decimal("90", deg).raw == 16384);
    CHECK(parse_decimal("1", deg).raw == 182); // 182.04
    CHECK(parse_decimal("+.5", q8).raw == 128);
    CHECK(parse_decimal("7.", q0).raw == 7);
    CHECK(parse_decimal("000000000000000000012.50000000000000000", q8).raw == 3200);
    CHECK(parse_decimal("1.5", q8).exact);
    CHECK_FALSE(parse_decimal("0.1", q8).exact);
    CHECK(parse_decimal("123456789012345", q0).status == DecimalStatus::too_long);
    CHECK(parse_decimal("0.000000000000001", q0).status == DecimalStatus::ok); // 1 significant
    CHECK(parse_decimal("0.000000000000001", q0).raw == 0);
    CHECK(parse_decimal("0.000000000000001", q0).residue == 1); // rounded down
    CHECK(parse_decimal("-0.6", q0).residue == 1);              // -1 is below -0.6
    CHECK(parse_decimal("0.6", q0).residue == -1);
    CHECK(parse_decimal("0.5", q0).exact == false);
    CHECK(parse_decimal("3", q0).residue == 0);
    CHECK(parse_decimal("0.0000000000000000000000000000001", q0).status ==
          DecimalStatus::too_precise);
    for (const char* bad : {"", "-", ".", "1.2.3", "1e5", "0x10", "--1", "1-", " 1"})
        CHECK(parse_decimal(bad, q8).status == DecimalStatus::malformed);
}

TEST_CASE("decimals format as the shortest text that parses back") {
    CHECK(format_decimal(640, {256, 1}) == "2.5");
    CHECK(format_decimal(512, {256, 1}) == "2");
    CHECK(format_decimal(1, {256, 1}) == "0.004");
    CHECK(format_decimal(-1, {256, 1}) == "-0.004");
    CHECK(format_decimal(32767, {256, 1}) == "127.996");
    CHECK(format_decimal(1, {32768, 1}) == "0.00003");
    CHECK(format_decimal(16384, {8192, 45}) == "90");
    CHECK(format_decimal(182, {8192, 45}) == "1");
    CHECK(format_decimal(-7, {1, 1}) == "-7");
    CHECK(format_decimal(0, {4096, 1}) == "0");
    // Every raw value of some formats survives the trip.
    for (const DecimalScale s :
         {DecimalScale{32768, 1}, DecimalScale{256, 1}, DecimalScale{8192, 45}})
        for (std::int64_t raw = -70000; raw <= 70000; raw += 7)
            CHECK(parse_decimal(format_decimal(raw, s), s).raw == raw);
}

TEST_CASE("the example file parses into exact raw keys") {
    const ParsedTracks r = parse_track_file(kExample, "demo.tracks");
    REQUIRE(r.ok());
    REQUIRE(r.set.tracks.size() == 4);
    const Track& zoom = r.set.tracks[0];
    CHECK(zoom.q == 8);
    CHECK(zoom.default_interp == Interp::catmull_rom);
    CHECK(zoom.keys[1].frame == 150);
    CHECK(zoom.keys[1].value[0] == 1024);
    CHECK(zoom.keys[2].interp == Interp::smooth);
    CHECK(zoom.keys[3].line == 6);
    CHECK(zoom.keys[3].column == 3);
    CHECK(sample(zoom, 150, EvalMode::spline)[0] == 1024);
    const Track& pos = r.set.tracks[1];
    CHECK(pos.dims == 3);
    CHECK(pos.after == Extrapolation::loop);
    CHECK(pos.keys[0].value[2] == -1600);
    CHECK(pos.keys[1].tcb.tension == 2048);
    CHECK(pos.keys[2].tcb.bias == -1024);
    const Track& spin = r.set.tracks[2];
    CHECK(spin.angle);
    CHECK(spin.shortest);
    CHECK(spin.keys[3].value[0] == 27307);       // 150 degrees as written
    CHECK(spin.resolved[3][0] == 27307 + 65536); // 510 degrees used
    CHECK(spin.keys[4].interp == Interp::hermite);
    CHECK(spin.keys[4].tangent_out[1] == 3641); // 20 degrees
    const Track& fade = r.set.tracks[3];
    CHECK(fade.dims == 1);
    CHECK(fade.before == Extrapolation::loop);
    CHECK(fade.keys[1].tangent_in[0] == -512);
    CHECK(sample(fade, 10, EvalMode::spline)[0] == 0);
    CHECK(r.set.find("cube.spin") == 2);
}

TEST_CASE("the error table: every malformed line reported with its position") {
    struct Case {
        const char* text;
        std::vector<std::string> expected;
    };
    const std::vector<Case> cases = {
        {"track a dims=2 q=8\n  0 1 2\n  10 1\n  5 1 2\n  20 1 2 3\n",
         {"demo.tracks:3:7: error: key has 1 value (expected 2 values, one per dimension)",
          "demo.tracks:4:3: error: key frame 5 is not after the previous key (expected a frame "
          "greater than 10)",
          "demo.tracks:5:10: error: key has 3 values (expected 2 values, one per dimension)"}},
        {"track a\n 0 1\n 0 2\n",
         {"demo.tracks:3:2: error: key frame 0 is not after the previous key (expected a frame "
          "greater than 0)"}},
        {"track a q=8\n 0 200\n 1 -128.002\n 2 127.998\n",
         {"demo.tracks:2:4: error: value '200' out of the 16-bit range for q=8 (expected -128 .. "
          "127.996)",
          "demo.tracks:3:4: error: value '-128.002' out of the 16-bit range for q=8 (expected -128 "
          ".. 127.996)"}},
        {"track a\n\t0\t1\tcubic\n",
         {"demo.tracks:2:6: error: unknown interpolation 'cubic' (expected step, linear, smooth, "
          "hermite, bezier, catmull-rom, tcb, auto-clamped or ramp)"}},
        {"track a interp=fast\n 0 1\n",
         {"demo.tracks:1:9: error: unknown interpolation 'fast' (expected step, linear, smooth, "
          "hermite, bezier, catmull-rom, tcb, auto-clamped or ramp)"}},
        {"track a\n 0 1x\n 1 1.2.3\n x 1\n 1.5 1\n 0.01s 1\n 2 123456789012345\n",
         {"demo.tracks:2:4: error: malformed number '1x' (expected a decimal number like -12.5)",
          "demo.tracks:3:4: error: malformed number '1.2.3' (expected a decimal number like -12.5)",
          "demo.tracks:4:2: error: unknown line starting 'x' (expected 'track NAME ...', "
          "'timeline ...' or a key: a time, then values)",
          "demo.tracks:5:2: error: malformed time '1.5' (expected a frame like 150, seconds like "
          "3.5s, beats like b12.5 or rows like r96)",
          "demo.tracks:6:2: error: time '0.01s' is not a whole frame: it falls between frames 0 "
          "and 1 (expected a time on a whole frame at 50 frames per second)",
          "demo.tracks:7:4: error: number '123456789012345' has 15 significant digits (expected "
          "at most 14 significant digits)"}},
        {"track a dims=2\n 0 1 2 linear 5\n 1 1 2 hermite 1 2 3\n 2 1 2 tension=2 wobble=1\n",
         {"demo.tracks:2:15: error: unexpected number '5' after 'linear' (expected numbers after "
          "hermite or bezier only)",
          "demo.tracks:3:16: error: hermite key has 3 tangent numbers (expected none or 4: 2 "
          "tangents leaving this key, then 2 arriving at the next)",
          "demo.tracks:4:16: error: tension '2' out of range (expected -1 .. 1)",
          "demo.tracks:4:18: error: unexpected 'wobble=1' (expected tension=X, continuity=X or "
          "bias=X after the values and interpolation)"}},
        {"track a\n 0 1 hermite 1\n 1 1 bezier 1 2 3\n",
         {"demo.tracks:2:14: error: hermite key has 1 tangent number (expected none or 2: 1 "
          "tangent leaving this key, then 1 arriving at the next)",
          "demo.tracks:3:13: error: bezier key has 3 handle numbers (expected none or 2: 1 handle "
          "offset from this key, then 1 from the next)"}},
        {"track a\n 0 0 hermite 0 40000\n 10 30000\n",
         {"demo.tracks:2:16: error: tangent '40000' out of the 16-bit range for q=0 (expected "
          "-32768 .. 32767)"}},
        {"track y interp=hermite\n  0 30000 hermite 30000 30000\n  10 32000\n",
         {"demo.tracks:2:3: error: segment to the next key overshoots the 16-bit range in "
          "dimension 1: reaches 33138 (expected a curve within -32768 .. 32767; move the keys "
          "closer or use gentler tangents)"}},
        {"track y q=8 interp=catmull-rom\n 0 -127\n 1 127\n",
         {"demo.tracks:2:2: error: automatic tangent 254 out of the 16-bit range in dimension 1 "
          "(expected a value within -128 .. 127.996; move the keys closer or use gentler "
          "tangents)"}},
        {"track r angle\n 0 0\n 10 270\n 20 99999999\n",
         {"demo.tracks:4:5: error: angle '99999999' out of range (expected -5898240 .. 5898240 "
          "degrees)"}},
        {"track r angle\n 0 0\n 10 270\n",
         {"demo.tracks:2:2: error: angle segment to the next key spans 270 degrees in dimension 1 "
          "(expected a span within -180 .. 179.995 degrees; add a key in between)"}},
        {"  0 1\ntrack z\ntrack 9x\n 0 1\ntrack y\n 0 1\ntrack y\n 0 1\n",
         {"demo.tracks:1:3: error: key outside a track (expected a 'track NAME' header first)",
          "demo.tracks:2:1: error: track 'z' has no keys (expected at least one key line after "
          "the header)",
          "demo.tracks:3:7: error: invalid track name '9x' (expected a name of at most 128 "
          "letters, digits, '_', '.' or '-' starting with a letter or '_')",
          "demo.tracks:7:7: error: duplicate track 'y', first defined on line 5 (expected each "
          "track once)"}},
        {"track a dims=9\n 0 1\ntrack b q=16\n 0 1\ntrack c q=2 angle colour=red after=bounce "
         "dims=2 dims=3\n 0 1 1\ntrack d shortest\n 0 0\ntrack\n",
         {"demo.tracks:1:9: error: invalid dimension count '9' (expected dims=1 .. dims=8)",
          "demo.tracks:3:9: error: invalid Q format '16' (expected q=0 .. q=15)",
          "demo.tracks:5:19: error: unknown track attribute 'colour=red' (expected dims=N, q=N, "
          "angle, orientation, shortest, interp=KIND, rocket=KIND, before=hold|loop or "
          "after=hold|loop)",
          "demo.tracks:5:30: error: invalid extrapolation 'bounce' (expected hold or loop)",
          "demo.tracks:5:50: error: duplicate attribute 'dims' (expected each attribute once)",
          "demo.tracks:5:9: error: an angle track has no Q format (expected either q=N or angle)",
          "demo.tracks:7:9: error: shortest without angle (expected shortest on angle tracks only)",
          "demo.tracks:9:6: error: missing track name (expected 'track NAME' followed by "
          "attributes)"}},
    };
    const auto joined = [](const std::vector<std::string>& lines) {
        std::string s;
        for (const std::string& l : lines)
            s += l + "\n";
        return s;
    };
    for (const Case& c : cases) {
        const std::string text = c.text;
        CAPTURE(text);
        CHECK(joined(errors(c.text)) == joined(c.expected));
    }
}

TEST_CASE("a schema names the tracks a demo needs and their dimensions") {
    const std::vector<TrackSpec> schema = {{"camera.zoom", 1}, {"camera.pos", 3}, {"fade", 1}};
    CHECK(errors("track camera.zoom\n 0 1\ntrack camera.pos dims=3\n 0 1 2 3\ntrack fade\n 0 0\n",
                 &schema)
              .empty());
    CHECK(errors("track camera.zoom\n 0 1\ntrack camera.pos dims=2\n 0 1 2\ntrack camera.fov\n 0 "
                 "1\n",
                 &schema) ==
          std::vector<std::string>{
              "demo.tracks:3:18: error: track 'camera.pos' has dims=2 (expected dims=3 for this "
              "track)",
              "demo.tracks:5:7: error: unknown track 'camera.fov' (expected one of camera.zoom, "
              "camera.pos or fade)",
              "demo.tracks:6:1: error: missing track 'fade' (expected a 'track fade dims=1' "
              "section)"});
    // Without dims= the header's name column is reported.
    CHECK(errors("track camera.pos\n 0 1\n", &schema).front() ==
          "demo.tracks:1:7: error: track 'camera.pos' has dims=1 (expected dims=3 for this track)");
}

TEST_CASE("a schema names the tracks that must be angle tracks, and no others") {
    const std::vector<TrackSpec> schema = {{"spin", 1, true}, {"zoom", 1, false}};
    CHECK(errors("track spin angle\n 0 90\ntrack zoom q=4\n 0 1\n", &schema).empty());
    CHECK(errors("track spin q=8\n 0 1\ntrack zoom angle\n 0 1\n", &schema) ==
          std::vector<std::string>{
              "demo.tracks:1:7: error: track 'spin' is not an angle track (expected 'angle' in its "
              "header)",
              "demo.tracks:3:7: error: track 'zoom' is an angle track (expected a q=N track)"});
    CHECK(errors("track zoom\n 0 1\n", &schema) ==
          std::vector<std::string>{"demo.tracks:2:1: error: missing track 'spin' (expected a "
                                   "'track spin dims=1 angle' section)"});
}

TEST_CASE(
    "many missing tracks are one error listing them; MissingTracks::allowed accepts a subset") {
    const std::vector<TrackSpec> schema = {{"camera.zoom", 1}, {"camera.pos", 3}, {"fade", 1}};
    CHECK(errors("", &schema) ==
          std::vector<std::string>{
              "demo.tracks:1:1: error: missing 3 tracks: 'camera.zoom', 'camera.pos', 'fade' "
              "(expected a 'track NAME' section for each)"});
    const ParsedTracks part =
        parse_track_file("track fade\n 0 1\n", "part.tracks", &schema, MissingTracks::allowed);
    CHECK(part.ok());
    REQUIRE(part.set.tracks.size() == 1);
    CHECK(part.set.tracks[0].name == "fade");
    // A subset is still checked against the schema.
    const ParsedTracks bad = parse_track_file("track fade dims=2\n 0 1 2\ntrack nope\n 0 1\n",
                                              "part.tracks", &schema, MissingTracks::allowed);
    REQUIRE(bad.diagnostics.size() == 2);
    CHECK(bad.diagnostics[0].text() ==
          "part.tracks:1:12: error: track 'fade' has dims=2 (expected dims=1 for this track)");
    CHECK(bad.diagnostics[1].text() == "part.tracks:3:7: error: unknown track 'nope' (expected one "
                                       "of camera.zoom, camera.pos or fade)");
}

TEST_CASE("every kind, angles, loops, tangents and tcb survive write then parse") {
    const ParsedTracks first = parse_track_file(kExample, "demo.tracks");
    REQUIRE(first.ok());
    TrackSet set = first.set;
    // Add programmatic tracks covering every kind and awkward raw values.
    knot::test::Rng rng(9);
    for (int kind = 0; kind < kInterpCount; ++kind) {
        Track t;
        t.name = std::string("kind.") + interp_name(static_cast<Interp>(kind));
        t.dims = 1 + kind % 4;
        t.q = (kind * 5) % 16;
        t.default_interp = static_cast<Interp>((kind + 3) % kInterpCount);
        t.after = kind % 2 ? Extrapolation::loop : Extrapolation::hold;
        t.before = kind % 3 ? Extrapolation::hold : Extrapolation::loop;
        for (int i = 0; i < 6; ++i) {
            Key k;
            k.frame = i * 17 + (i % 2);
            k.interp = static_cast<Interp>((kind + i) % kInterpCount);
            for (int d = 0; d < t.dims; ++d) {
                k.value[static_cast<std::size_t>(d)] = rng.range(-2000, 2000);
                if (k.interp == Interp::hermite || k.interp == Interp::bezier) {
                    k.tangent_out[static_cast<std::size_t>(d)] = rng.range(-300, 300);
                    k.tangent_in[static_cast<std::size_t>(d)] = rng.range(-300, 300);
                }
            }
            if (i == 2) k.tcb = Tcb{rng.range(-4096, 4096), rng.range(-4096, 4096), -4096};
            t.keys.push_back(k);
        }
        set.tracks.push_back(t);
    }
    Track spin;
    spin.name = std::string("spin");
    spin.angle = true;
    for (int i = 0; i < 5; ++i) {
        Key k;
        k.frame = -50 + 25 * i;
        k.value[0] = -200000 + 30001 * i;
        k.interp = Interp::catmull_rom;
        spin.keys.push_back(k);
    }
    set.tracks.push_back(spin);

    const std::string text = write_track_file(set);
    const ParsedTracks back = parse_track_file(text, "written.tracks");
    std::string problems;
    for (const Diagnostic& d : back.diagnostics)
        problems += d.text() + "\n";
    CAPTURE(problems);
    REQUIRE(back.ok());
    REQUIRE(back.set.tracks.size() == set.tracks.size());
    for (std::size_t i = 0; i < set.tracks.size(); ++i) {
        CAPTURE(set.tracks[i].name);
        CHECK(same_definition(set.tracks[i], back.set.tracks[i]));
    }
    CHECK(write_track_file(back.set) == text);
}

TEST_CASE("the canonical text of a small set") {
    Track t =
        knot::test::track1({{0, 512, Interp::catmull_rom}, {75, 640, Interp::hermite}, {100, 0}});
    t.name = std::string("zoom");
    t.q = 8;
    t.default_interp = Interp::catmull_rom;
    t.after = Extrapolation::loop;
    t.keys[1].tangent_out[0] = 128;
    t.keys[2].tcb.tension = 1024;
    TrackSet set;
    set.tracks.push_back(t);
    CHECK(write_track_file(set) == "# knot track file (format: docs/tracks.md)\n"
                                   "\n"
                                   "track zoom dims=1 q=8 interp=catmull-rom after=loop\n"
                                   "  0 2\n"
                                   "  75 2.5 hermite 0.5 0\n"
                                   "  100 0 linear tension=0.25\n");
}

TEST_CASE("garbage never crashes and the error count is capped") {
    knot::test::Rng rng(11);
    const std::string alphabet = "track dims=q=angle shortest interp=tcb 0123456789.-+s#\n\t =x";
    for (int n = 0; n < 300; ++n) {
        std::string text;
        const int len = rng.range(0, 400);
        for (int i = 0; i < len; ++i)
            text += n % 2 ? static_cast<char>(rng.range(0, 255))
                          : alphabet[static_cast<std::size_t>(
                                rng.range(0, static_cast<int>(alphabet.size()) - 1))];
        const ParsedTracks r = parse_track_file(text, "fuzz");
        CHECK(r.diagnostics.size() <= static_cast<std::size_t>(kMaxDiagnostics));
    }
    std::string many;
    for (int i = 0; i < 500; ++i)
        many += "bad line\n";
    const ParsedTracks r = parse_track_file(many, "many");
    REQUIRE(r.diagnostics.size() == static_cast<std::size_t>(kMaxDiagnostics));
    CHECK(r.diagnostics.back().text() ==
          "many:100:1: error: too many errors, stopping here (expected at most 100 errors)");
    const std::string long_line = "track a\n" + std::string(5000, '1') + "\n";
    CHECK(errors(long_line) ==
          std::vector<std::string>{"demo.tracks:2:4097: error: line is 5000 characters long "
                                   "(expected at most 4096 characters a line)"});
}
