// File names with a newline, a tab or an escape byte in them: every message
// that names one shows it quoted and escaped on one line (splines/shown_path),
// for inputs and outputs alike; plain names are shown as they are.
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace knot::test;

TEST_CASE("a path with control characters stays on one line in every message that names it") {
    const std::string d = fresh_dir("ctl_paths");
    // The test folder's own name is plain, so it shows as it is.
    write_text(d + "/t\x1b.tracks", "track fade q=8\n  0 1 banana\n");
    write_text(d + "/ok\n.tracks", "track fade q=8\n  0 1\n");
    write_text(d + "/e\t.ogg", "");
    struct Case {
        std::string args;
        int status;
        std::string out, err;
    };
    const std::string q = "\"" + d; // the quoted form starts with the folder
    const Case cases[] = {
        {"tracks check '" + d + "/a\nb'", 1, "",
         q + "/a\\nb\": error: cannot read the track file: No such file or directory\n" + q +
             "/a\\nb\": 1 error\n"},
        {"tracks check '" + d + "/t\x1b.tracks'", 1, "",
         q +
             "/t\\x1b.tracks\":2:7: error: unknown interpolation 'banana' (expected step, "
             "linear, smooth, hermite, bezier, catmull-rom, tcb, auto-clamped or ramp)\n" +
             q + "/t\\x1b.tracks\": 1 error\n"},
        {"tracks check '" + d + "/ok\n.tracks'", 0,
         q + "/ok\\n.tracks\": OK, 1 track, 1 key\n" + q +
             "/ok\\n.tracks\": note: 1 of 47 tracks from this file (fade), the other 46 built "
             "in (knot tracks list shows them all)\n",
         ""},
        {"render --from 0 --to 0 --tracks '" + d + "/a\tb'", 1, "",
         q + "/a\\tb\": error: cannot read the track file: No such file or directory\n"},
        {"render --from 0 --to 0 --y4m '" + d + "/no\ndir/v.y4m'", 1, "",
         "knot: cannot write " + q + "/no\\ndir/v.y4m\": No such file or directory\n"},
        {"render --from 0 --to 0 --out '" + d + "/f\nx'", 0,
         "knot render: 1 frame, " + q + "/f\\nx/frame_00000.png\"\n", ""},
        {"render --from 0 --to 0 --out '" + d + "/slash/'", 0,
         "knot render: 1 frame, " + d + "/slash/frame_00000.png\n", ""}, // no doubled slash
        {"render --from 0 --to 0 --wav '" + d + "/w\n.wav'", 0,
         "knot render: 1 frame of sound (960 samples at 48000 Hz) in " + q + "/w\\n.wav\"\n", ""},
        {"render --from 0 --to 0 --texture 'morph.checks=" + d + "/t\n.png'", 1, "",
         "knot: " + q + "/t\\n.png\": cannot read the texture file: No such file or directory\n"},
        {"render --texture 'a\nb'", 2, "",
         "knot: --texture 'a\\nb': expected NAME=FILE.png (NAME one of morph.checks, "
         "tunnel.wall, chrome.map) (see knot render --help)\n"},
        {"render --from 0 --to 0 --music '" + d + "/m\n.xm' --wav '" + d + "/m.wav'", 1, "",
         "knot: " + q + "/m\\n.xm\": cannot read the music file: No such file or directory\n"},
        {"render --from 0 --to 0 --music '" + d + "/e\t.ogg' --wav '" + d + "/e.wav'", 1, "",
         "knot: " + q + "/e\\t.ogg\": the music file is empty\n"},
        {"plot fade --from 0 --to 10 --out '" + d + "/p\n.png'", 0,
         "knot plot: " + q + "/p\\n.png\" (960x540, frames 0..10)\n", ""},
        {"tracks dump --out '" + d + "/x\ty/t'", 1, "",
         "knot: cannot write " + q + "/x\\ty/t\": No such file or directory\n"},
        {"tracks import-rocket '" + d + "/a\n.rocket'", 1, "",
         "knot: cannot read " + q + "/a\\n.rocket\": No such file or directory\n"},
        {"tracks export-rocket '" + d + "/r\n.txt'", 2, "",
         "knot: export-rocket writes FILE.rocket, not '" + q +
             "/r\\n.txt\"' (see knot tracks export-rocket --help)\n"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot(c.args, "ctl_paths");
        CHECK(r.status == c.status);
        CHECK(r.out == c.out);
        CHECK(r.err == c.err);
    }
}

TEST_CASE("an output that is its input, named with a newline: one line") {
    const std::string d = fresh_dir("ctl_clash");
    write_text(d + "/in\n.tracks", "track fade q=8\n  0 1\n");
    const auto r = run_knot("render --from 0 --to 0 --tracks '" + d + "/in\n.tracks' --wav '" + d +
                                "/in\n.tracks'",
                            "ctl_clash");
    CHECK(r.status == 2);
    CHECK(r.err == "knot: --wav \"" + d + "/in\\n.tracks\" is the input --tracks \"" + d +
                       "/in\\n.tracks\": knot never writes over its inputs (see knot render "
                       "--help)\n");
}
