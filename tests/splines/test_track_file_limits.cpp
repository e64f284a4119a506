// The track parser's limits and its messages for input a person gets wrong:
// a byte-order mark, nan/inf, tiny and over-precise numbers, parameters just
// outside their range, too many tracks or keys, repeated tcb parameters and
// the wrong number of bezier handles; lines that are no track file's at all.
#include "splines/track_file.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace knot;

namespace {

std::vector<std::string> errors(const std::string& text) {
    std::vector<std::string> out;
    for (const Diagnostic& d : parse_track_file(text, "demo.tracks").diagnostics)
        out.push_back(d.text());
    return out;
}

using Lines = std::vector<std::string>;

// Each text gives exactly its one error line.
struct OneError {
    std::string text;
    std::string error;
};
std::string repeat(const std::string& s, int n) {
    std::string out;
    for (int i = 0; i < n; ++i)
        out += s;
    return out;
}

void check_errors(const std::vector<OneError>& cases) {
    for (const OneError& c : cases) {
        CAPTURE(c.text);
        CHECK(errors(c.text) == Lines{c.error});
    }
}

} // namespace

TEST_CASE("a UTF-8 byte-order mark is accepted") {
    const ParsedTracks p = parse_track_file("\xEF\xBB\xBFtrack a\n 0 1\n", "bom.tracks");
    CHECK(p.ok());
    REQUIRE(p.set.tracks.size() == 1);
    CHECK(p.set.tracks[0].name == "a");
    // Only at the very start: elsewhere it is an unknown token.
    CHECK_FALSE(parse_track_file("track a\n\xEF\xBB\xBF 0 1\n", "x.tracks").ok());
}

TEST_CASE("nan and inf are named as not numbers, once") {
    check_errors({
        {"track a\n 0 nan\n",
         "demo.tracks:2:4: error: 'nan' is not a number (expected a decimal number like -12.5)"},
        {"track a dims=2\n 0 1 -Inf\n",
         "demo.tracks:2:6: error: '-Inf' is not a number (expected a decimal number like -12.5)"},
        {"track a\n 0 1 tcb tension=NaN\n",
         "demo.tracks:2:18: error: 'NaN' is not a number (expected a decimal number like -12.5)"},
        {"track a\n 0 0 hermite infinity 1\n 1 0\n",
         "demo.tracks:2:14: error: 'infinity' is not a number (expected a decimal number like "
         "-12.5)"},
    });
}

TEST_CASE("significant digits are counted properly; tiny values round or are refused clearly") {
    const ParsedTracks tiny = parse_track_file("track a q=15\n 0 0.00000000000000000000001\n", "t");
    REQUIRE(tiny.ok()); // one significant digit; rounds to raw 0
    CHECK(tiny.set.tracks[0].keys[0].value[0] == 0);
    const ParsedTracks small = parse_track_file("track a q=15\n 0 0.0000152587890625\n", "t");
    REQUIRE(small.ok()); // 2^-16: half a step at q=15, rounds away from zero to 1
    CHECK(small.set.tracks[0].keys[0].value[0] == 1);
    CHECK(errors("track a\n 0 0.12345678901234567\n") ==
          Lines{"demo.tracks:2:4: error: number '0.12345678901234567' has 17 significant digits "
                "(expected at most 14 significant digits)"});
    CHECK(errors("track a\n 0 0.0000000000000000000000000000001\n") ==
          Lines{"demo.tracks:2:4: error: number '0.0000000000000000000000000000001' has 31 "
                "digits after the point (expected at most 30 (the smallest step of any track is "
                "1/32768; write 0 for less))"});
    CHECK(errors("track a\n 0 12.50000000000000000000000000000000000000\n").empty());
}

TEST_CASE("tcb parameters are range-checked before rounding") {
    check_errors({
        {"track a\n 0 1 tcb tension=1.0001\n",
         "demo.tracks:2:18: error: tension '1.0001' out of range (expected -1 .. 1)"},
        {"track a\n 0 1 tcb bias=-1.00001\n",
         "demo.tracks:2:15: error: bias '-1.00001' out of range (expected -1 .. 1)"},
    });
    const ParsedTracks p =
        parse_track_file("track a\n 0 1 tcb tension=1 continuity=-1 bias=0.99999\n", "t");
    REQUIRE(p.ok());
    CHECK(p.set.tracks[0].keys[0].tcb == Tcb{4096, -4096, 4096}); // 0.99999 rounds to 1
}

TEST_CASE("repeated tcb parameters and a wrong bezier handle count") {
    check_errors({
        {"track a\n 0 1 tcb tension=0.5 tension=0.5\n",
         "demo.tracks:2:22: error: duplicate tension (expected each tcb parameter once)"},
        {"track a\n 0 1 continuity=0 bias=0 continuity=1\n",
         "demo.tracks:2:26: error: duplicate continuity (expected each tcb parameter once)"},
        {"track a dims=2\n 0 0 0 bezier 1 2 3\n 1 0 0\n",
         "demo.tracks:2:15: error: bezier key has 3 handle numbers (expected none or 4: 2 handle "
         "offsets from this key, then 2 from the next)"},
        {"track a dims=2\n 0 0 0 bezier 1 2 3 4 5\n 1 0 0\n",
         "demo.tracks:2:15: error: bezier key has 5 handle numbers (expected none or 4: 2 handle "
         "offsets from this key, then 2 from the next)"},
    });
}

TEST_CASE("at most kMaxTracks tracks") {
    std::string text;
    for (int i = 0; i <= kMaxTracks; ++i)
        text += "track t" + std::to_string(i) + "\n 0 1\n";
    const ParsedTracks p = parse_track_file(text, "demo.tracks");
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].text() ==
          "demo.tracks:" + std::to_string(2 * kMaxTracks + 1) +
              ":1: error: too many tracks (expected at most 1024 tracks)");
    text.resize(text.size() - std::string("track t1024\n 0 1\n").size());
    CHECK(parse_track_file(text, "demo.tracks").ok());
}

TEST_CASE("at most kMaxKeysPerTrack keys a track, reported once") {
    std::string text = "track a\n";
    for (int i = 0; i < kMaxKeysPerTrack + 2; ++i)
        text += std::to_string(i) + " 0\n";
    const ParsedTracks p = parse_track_file(text, "demo.tracks");
    REQUIRE(p.diagnostics.size() == 1);
    CHECK(p.diagnostics[0].text() ==
          "demo.tracks:" + std::to_string(kMaxKeysPerTrack + 2) +
              ":1: error: too many keys (expected at most 65536 keys a track and 1048576 in a "
              "file)");
    std::string ok = "track a\n";
    for (int i = 0; i < kMaxKeysPerTrack; ++i)
        ok += std::to_string(i) + " 0\n";
    const ParsedTracks q = parse_track_file(ok, "demo.tracks");
    REQUIRE(q.ok());
    CHECK(q.set.tracks[0].keys.size() == static_cast<std::size_t>(kMaxKeysPerTrack));
}

TEST_CASE("a line that is no header and no key, a file that is not text") {
    const std::string unknown = "unknown line starting 'trak' (expected 'track NAME ...', "
                                "'timeline ...' or a key: a time, then values)";
    CHECK(errors("trak a\n 0 1\n") ==
          Lines{"demo.tracks:1:1: error: " + unknown,
                "demo.tracks:2:2: error: key outside a track (expected a 'track NAME' header "
                "first)"});
    check_errors({
        // After a good track: the typo is named, the track before it kept.
        {"track a\n 0 1\n  trak b\n", "demo.tracks:3:3: error: " + unknown},
        // Times of every unit and sign still read as keys, malformed or not.
        {"track a\n b-1x 1\n", "demo.tracks:2:2: error: malformed time 'b-1x' (expected a frame "
                               "like 150, seconds like 3.5s, beats like b12.5 or rows like r96)"},
        {"track a\n inf 1\n", "demo.tracks:2:2: error: malformed time 'inf' (expected a frame "
                              "like 150, seconds like 3.5s, beats like b12.5 or rows like r96)"},
        {"track a\n 999999999999999 1\n",
         "demo.tracks:2:2: error: time '999999999999999' has too many digits (expected at most "
         "14 significant digits)"},
        {"track a\n 0.0000000000000000000000000000001s 1\n",
         "demo.tracks:2:2: error: time '0.0000000000000000000000000000001s' has too many digits "
         "(expected at most 30 digits after the point)"},
        // A value that is no number: one error naming it (it was "key has 0
        // values" and then "unknown interpolation 'abc'").
        {"track a\n 0 abc\n",
         "demo.tracks:2:4: error: malformed number 'abc' (expected a decimal number like -12.5)"},
        {"track a dims=2\n 0 1 \xD9\xA1\n", // an Arabic-Indic digit one
         "demo.tracks:2:6: error: malformed number '\xD9\xA1' (expected a decimal number like "
         "-12.5)"},
        // A token in messages: 40 characters, UTF-8 kept whole (it was one
        // '?' a byte), a control character as '?'.
        {"track a\n 0 1 " + repeat("\xC3\xA9", 41) + "\n",
         "demo.tracks:2:6: error: unknown interpolation '" + repeat("\xC3\xA9", 40) +
             "...' (expected step, linear, smooth, hermite, bezier, catmull-rom, tcb, "
             "auto-clamped or ramp)"},
        {"track a\n 0 1 x\xE2\x80\xAEy\n", // a right-to-left override: '?'
         "demo.tracks:2:6: error: unknown interpolation 'x?y' (expected step, linear, smooth, "
         "hermite, bezier, catmull-rom, tcb, auto-clamped or ramp)"},
        {"track a\n 0 1 x\x1b[2Jy\n",
         "demo.tracks:2:6: error: unknown interpolation 'x?[2Jy' (expected step, linear, smooth, "
         "hermite, bezier, catmull-rom, tcb, auto-clamped or ramp)"},
        {"track a\n -b4 1\n", "demo.tracks:2:2: error: malformed time '-b4' (expected a frame "
                              "like 150, seconds like 3.5s, beats like b12.5 or rows like r96)"},
        {"track a\n 99999999999999 1\n",
         "demo.tracks:2:2: error: key frame 99999999999999 out of range (expected a frame within "
         "-33554432 .. 33554432)"},
        // UTF-16 (either byte order) and binary files: one error, at the
        // byte-order mark or the first NUL byte.
        {std::string("\xFF\xFEt\0r\0a\0c\0k\0", 12),
         "demo.tracks:1:1: error: not a text file knot reads: UTF-16 (its byte-order mark) "
         "(expected UTF-8 text)"},
        {std::string("\xFE\xFF\0t\0r", 6),
         "demo.tracks:1:1: error: not a text file knot reads: UTF-16 (its byte-order mark) "
         "(expected UTF-8 text)"},
        {std::string("\xFF\xFE\0\0t\0\0\0", 8),
         "demo.tracks:1:1: error: not a text file knot reads: UTF-32 (its byte-order mark) "
         "(expected UTF-8 text)"},
        {std::string("\0\0\xFE\xFF\0\0\0t", 8),
         "demo.tracks:1:1: error: not a text file knot reads: UTF-32 (its byte-order mark) "
         "(expected UTF-8 text)"},
        {std::string("track a\n 0 1\n\x1f\x8b\x08\0", 17),
         "demo.tracks:3:4: error: not a text file: a NUL byte (expected UTF-8 text)"},
        // A Rocket project where a track file goes: one error pointing to
        // import-rocket, not 100 "unknown line" errors.
        {"<?xml version=\"1.0\"?>\n<sync>\n <tracks/>\n</sync>\n",
         "demo.tracks:1:1: error: an XML file (a Rocket project?), not a track file (expected a "
         "knot track file; knot tracks import-rocket reads Rocket projects)"},
        {"\n  <rootElement>\n", "demo.tracks:2:3: error: an XML file (a Rocket project?), not a "
                                "track file (expected a knot track file; knot tracks "
                                "import-rocket reads Rocket projects)"},
        // Another encoding: one error at the first byte that is not UTF-8,
        // however many lines follow (Latin-1's e-acute in a comment, then in
        // every later line). Well-formed UTF-8 in a comment is text like any.
        {"track a # caf\xC3\xA9 \xE9t\xE9\n" + std::string(200, '\xE9') + "\n",
         "demo.tracks:1:17: error: not UTF-8 text: byte 0xE9 (another encoding, such as Latin-1, "
         "or a binary file) (expected UTF-8 text)"},
        // Lines ended by CR alone: one error at the first (a CR LF is a line end).
        {"track a\r\n 0 1\r 1 2\r", "demo.tracks:2:5: error: a carriage return that ends no "
                                    "line (classic Mac OS line ends?) (expected lines ended by LF "
                                    "or CR LF)"},
        // After a UTF-8 byte-order mark: columns as the parser counts them.
        {"\xEF\xBB\xBFtrack a # \xE9\n",
         "demo.tracks:1:11: error: not UTF-8 text: byte 0xE9 (another encoding, such as Latin-1, "
         "or a binary file) (expected UTF-8 text)"},
        {"\xEF\xBB\xBF<?xml version=\"1.0\"?>\n",
         "demo.tracks:1:1: error: an XML file (a Rocket project?), not a track file (expected a "
         "knot track file; knot tracks import-rocket reads Rocket projects)"},
        {"track a\n 0 1\n 1 \xC0\xAF\n", // an overlong '/'
         "demo.tracks:3:4: error: not UTF-8 text: byte 0xC0 (another encoding, such as Latin-1, "
         "or a binary file) (expected UTF-8 text)"},
        {"track a\n 0 1 # \xED\xA0\x80\n", // a UTF-16 surrogate
         "demo.tracks:2:8: error: not UTF-8 text: byte 0xED (another encoding, such as Latin-1, "
         "or a binary file) (expected UTF-8 text)"},
        {"track a\n 0 1 # \xF0\x9F\x98\n", // cut short at the line's end
         "demo.tracks:2:8: error: not UTF-8 text: byte 0xF0 (another encoding, such as Latin-1, "
         "or a binary file) (expected UTF-8 text)"},
    });
}

TEST_CASE("a CRLF line's CR does not count toward its length") {
    const std::string key = " 0 1" + std::string(kMaxLineLength - 4, ' ');
    REQUIRE(key.size() == kMaxLineLength);
    CHECK(parse_track_file("track a\r\n" + key + "\r\n", "crlf.tracks").ok());
    CHECK(errors("track a\n" + key + " \r\n") ==
          Lines{"demo.tracks:2:4097: error: line is 4097 characters long (expected at most 4096 "
                "characters a line)"});
}

TEST_CASE("a track name of 128 characters is taken, 129 is refused naming the limit") {
    CHECK(parse_track_file("track " + std::string(128, 'a') + "\n 0 1\n", "x.tracks").ok());
    CHECK(errors("track " + std::string(129, 'a') + "\n 0 1\n") ==
          Lines{"demo.tracks:1:7: error: invalid track name "
                "'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...' (expected a name of at most 128 "
                "letters, digits, '_', '.' or '-' starting with a letter or '_')"});
}

TEST_CASE("UTF-8 beyond ASCII in a comment is text like any other") {
    CHECK(parse_track_file(
              "# caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8E\xB5\ntrack a # \xC3\xA9t\xC3\xA9\n 0 1\n",
              "utf8.tracks")
              .ok());
}
