// `knot tracks export-rocket` / `import-rocket` as a user runs them: the
// demo's tracks moved onto rows and Rocket's kinds go to a .rocket project
// and to .track files and come back with the same values at every row, in
// both modes; bad files and flags fail with one clear line.
#include "splines/track_file.hpp"
#include "tools_test_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

using namespace knot;
using knot::test::run_knot;

namespace {

// The demo's tracks with every key moved to the row at or before it (later
// keys landing on the same row left out) and every kind Rocket cannot show
// turned into the track's rocket= kind: tracks that use only Rocket's kinds.
TrackSet rocket_kind_tracks() {
    const ParsedTracks p = parse_track_file(knot::test::dumped_tracks(), "dump");
    REQUIRE(p.ok());
    TrackSet set = p.set;
    const Timeline& tl = set.timeline;
    for (Track& t : set.tracks) {
        if (t.orientation) continue; // stays in knot's file, as it is
        std::vector<Key> keys;
        for (Key k : t.keys) {
            k.frame = static_cast<Frame>(row_to_frame(tl, frame_to_row(tl, k.frame)));
            if (!keys.empty() && keys.back().frame >= k.frame) continue;
            if (k.interp != Interp::step && k.interp != Interp::smooth && k.interp != Interp::ramp)
                k.interp = t.rocket;
            k.tcb = Tcb{};
            k.unit = TimeUnit::frames;
            keys.push_back(k);
        }
        t.keys = keys;
        t.before = t.after = Extrapolation::hold;
        REQUIRE_MESSAGE(try_build_track(t).empty(), t.name);
    }
    return set;
}

void same_at_every_row(const TrackSet& a, const TrackSet& b) {
    REQUIRE(a.tracks.size() == b.tracks.size());
    const Timeline& tl = a.timeline;
    for (std::size_t i = 0; i < a.tracks.size(); ++i) {
        CAPTURE(a.tracks[i].name);
        REQUIRE(b.tracks[i].name == a.tracks[i].name);
        int differ = 0;
        for (std::int64_t row = 0; row_to_frame(tl, row) < 3500; ++row)
            for (EvalMode m : {EvalMode::spline, EvalMode::linear}) {
                const auto f = static_cast<Frame>(row_to_frame(tl, row));
                differ += sample(a.tracks[i], f, m) != sample(b.tracks[i], f, m);
            }
        CHECK(differ == 0);
    }
}

TrackSet parse_file(const std::string& path) {
    const ParsedTracks p = parse_track_file(knot::test::read_file(path), path);
    for (const Diagnostic& d : p.diagnostics)
        MESSAGE(d.text());
    REQUIRE(p.ok());
    return p.set;
}

} // namespace

TEST_CASE("export-rocket / import-rocket: .rocket and .track round trips, every row") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket");
    const TrackSet original = rocket_kind_tracks();
    const std::string src = dir + "/rows.tracks";
    knot::test::write_text(src, write_track_file(original));

    auto r = run_knot("tracks export-rocket '" + dir + "/rows.rocket' --track-files '" + dir +
                          "/sync' --tracks '" + src + "'",
                      "rocket_export");
    INFO(r.err);
    REQUIRE(r.status == 0);
    // Nothing lost (every key on a row, every kind Rocket's) but the
    // orientation track, which is not a Rocket track and says so.
    CHECK(r.err ==
          "knot: note: track 'morph.rot' is an orientation track: not exported (Rocket has no "
          "rotation keys)\n");
    CHECK(r.out.find("wrote " + dir + "/rows.rocket: ") == 0);
    CHECK(knot::test::exists(dir + "/sync/sync_torus.camera.pos.x.track"));
    CHECK(knot::test::exists(dir + "/sync/sync_fade.track"));

    r = run_knot("tracks import-rocket '" + dir + "/rows.rocket' --tracks '" + src + "' --out '" +
                     dir + "/back.tracks'",
                 "rocket_import");
    INFO(r.err);
    REQUIRE(r.status == 0);
    same_at_every_row(original, parse_file(dir + "/back.tracks"));

    std::string files;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/sync"))
        files += " '" + e.path().string() + "'";
    r = run_knot("tracks import-rocket" + files + " --tracks '" + src + "' --out '" + dir +
                     "/back2.tracks'",
                 "rocket_import_tracks");
    INFO(r.err);
    REQUIRE(r.status == 0);
    same_at_every_row(original, parse_file(dir + "/back2.tracks"));
    // The imported file is a demo track file.
    CHECK(run_knot("tracks check '" + dir + "/back2.tracks'", "rocket_check").status == 0);
}

TEST_CASE("import-rocket --out may be its own --tracks file: the Rocket keys merged into it") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_merge");
    const std::string mine = dir + "/mine.tracks";
    knot::test::write_text(mine, "# my notes\ntrack fade q=8\n  0 1   # keep me?\n  30 0.5\n");
    knot::test::write_text(dir + "/edit.rocket",
                           "<sync rows=\"100\">\n <tracks>\n  <track name=\"fade\">\n"
                           "   <key row=\"0\" value=\"0.25\" interpolation=\"0\"/>\n"
                           "  </track>\n </tracks>\n</sync>\n");
    const auto r = run_knot("tracks import-rocket '" + dir + "/edit.rocket' --tracks '" + mine +
                                "' --out '" + mine + "'",
                            "rocket_merge");
    INFO(r.err);
    REQUIRE(r.status == 0);
    // Read whole before it is replaced; written canonical, every track of
    // the demo in it, the comments gone (docs/rocket.md says so).
    const TrackSet merged = parse_file(mine);
    CHECK(merged.tracks.size() ==
          parse_track_file(knot::test::dumped_tracks(), "demo").set.tracks.size());
    const auto fade = std::find_if(merged.tracks.begin(), merged.tracks.end(),
                                   [](const Track& t) { return t.name == "fade"; });
    REQUIRE(fade != merged.tracks.end());
    REQUIRE(fade->keys.size() == 1);
    CHECK(fade->keys[0].frame == 0);
    CHECK(fade->keys[0].value[0] == 64); // 0.25 in q=8
    CHECK(knot::test::read_file(mine).find("# my notes") == std::string::npos);
}

TEST_CASE("export-rocket of the demo itself reports what Rocket cannot carry") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_demo");
    const auto r = run_knot("tracks export-rocket '" + dir + "/demo.rocket'", "rocket_export_demo");
    REQUIRE(r.status == 0);
    // The demo's keys are on frames, not all on rows: one line a track
    // names them (it was one a key: 188 lines in all, now 53).
    CHECK(r.err.find("knot: note: track '") != std::string::npos);
    CHECK(r.err.find(" are not on a row: each exported at the nearest row (frame ") !=
          std::string::npos);
    CHECK(knot::test::line_count(r.err) < 80);
}

TEST_CASE("export-rocket and import-rocket take an upper-case .ROCKET as other outputs take .PNG; "
          "a .track keeps Rocket's own name") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_upper");
    const auto out = run_knot("tracks export-rocket '" + dir + "/DEMO.ROCKET'", "rocket_upper");
    CHECK(out.status == 0);
    REQUIRE(run_knot("tracks export-rocket '" + dir + "/demo.rocket'", "rocket_lower").status == 0);
    CHECK(knot::test::read_file(dir + "/DEMO.ROCKET") ==
          knot::test::read_file(dir + "/demo.rocket"));
    // Read back as the lower-case name is: the same track file.
    const auto in = run_knot("tracks import-rocket '" + dir + "/DEMO.ROCKET'", "rocket_upper_in");
    CHECK(in.status == 0);
    CHECK(!in.out.empty());
    CHECK(in.out ==
          run_knot("tracks import-rocket '" + dir + "/demo.rocket'", "rocket_lower_in").out);
    // A .track file's name is Rocket's own (a player opens sync_NAME.track by
    // that name): an upper-case one is refused, saying so.
    REQUIRE(
        run_knot("tracks export-rocket --track-files '" + dir + "/t'", "rocket_upper_tf").status ==
        0);
    std::filesystem::copy_file(dir + "/t/sync_fade.track", dir + "/t/sync_fade.TRACK");
    const auto upper_track =
        run_knot("tracks import-rocket '" + dir + "/t/sync_fade.TRACK'", "rocket_upper_track");
    CHECK(upper_track.status == 1);
    CHECK(upper_track.err == "knot: " + dir +
                                 "/t/sync_fade.TRACK: error: not named sync_NAME.track (see "
                                 "--prefix)\n");
}

TEST_CASE("export-rocket - writes the project to stdout and says so on stderr") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_stdout");
    const auto r = run_knot("tracks export-rocket -", "rocket_stdout");
    CHECK(r.status == 0);
    // The same bytes as the file export.
    REQUIRE(
        run_knot("tracks export-rocket '" + dir + "/demo.rocket'", "rocket_stdout_file").status ==
        0);
    CHECK(r.out == knot::test::read_file(dir + "/demo.rocket"));
    CHECK(r.err.find("wrote stdout: 90 Rocket tracks, ") != std::string::npos);
}

TEST_CASE("import-rocket and export-rocket: bad files and flags") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_bad");
    knot::test::write_text(dir + "/bad.rocket",
                           "<sync>\n <tracks>\n  <track name=\"fade\">\n </tracks>\n");
    auto r = run_knot("tracks import-rocket '" + dir + "/bad.rocket'", "rocket_bad_xml");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: " + dir +
                       "/bad.rocket:4:4: error: malformed XML: mismatched tag (expected a "
                       "Rocket project file)\n");
    CHECK(r.out.empty());

    knot::test::write_text(dir + "/sync_fade.track", std::string("\x01\x00\x00\x00\x00\x00", 6));
    r = run_knot("tracks import-rocket '" + dir + "/sync_fade.track'", "rocket_bad_track");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: " + dir +
                       "/sync_fade.track: error: truncated: 6 bytes for 1 keys (expected 13)\n");

    knot::test::write_text(dir + "/other_fade.track", std::string("\x00\x00\x00\x00", 4));
    r = run_knot("tracks import-rocket '" + dir + "/other_fade.track'", "rocket_bad_prefix");
    CHECK(r.status == 1);
    CHECK(r.err.find("error: not named sync_NAME.track (see --prefix)") != std::string::npos);
    r = run_knot("tracks import-rocket --prefix other '" + dir + "/other_fade.track' --out '" +
                     dir + "/p.tracks'",
                 "rocket_prefix");
    CHECK(r.status == 0); // an empty fade track: the demo's fade keeps its keys

    knot::test::write_text(dir + "/x.txt", "");
    r = run_knot("tracks import-rocket '" + dir + "/x.txt'", "rocket_bad_ext");
    CHECK(r.status == 2);
    r = run_knot("tracks export-rocket", "rocket_no_args");
    CHECK(r.status == 2);
    CHECK(r.err.find("export-rocket needs FILE.rocket, --track-files DIR or both") !=
          std::string::npos);
    r = run_knot("tracks export-rocket '" + dir + "/no/such/dir/x.rocket'", "rocket_unwritable");
    CHECK(r.status == 1);
    CHECK(r.err.find("no/such/dir/x.rocket") != std::string::npos);
}

TEST_CASE("import-rocket leaves out the Rocket tracks the demo does not read: its file is one "
          "every command takes") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_extra");
    // The editor's project: the demo's fade, a column of the user's own, a
    // name knot could not even spell, and a vector of three of them.
    knot::test::write_text(dir + "/extra.rocket",
                           "<sync rows=\"100\"><tracks>"
                           "<track name=\"fade\"><key row=\"0\" value=\"0.5\" "
                           "interpolation=\"0\"/></track>"
                           "<track name=\"my.column\"><key row=\"4\" value=\"2\" "
                           "interpolation=\"0\"/></track>"
                           "<track name=\"bad name\"><key row=\"1\" value=\"1\" "
                           "interpolation=\"0\"/></track>"
                           "<track name=\"mine.x\"><key row=\"1\" value=\"1\" "
                           "interpolation=\"0\"/></track>"
                           "<track name=\"mine.y\"><key row=\"1\" value=\"1\" "
                           "interpolation=\"0\"/></track>"
                           "<track name=\"mine.z\"><key row=\"1\" value=\"1\" "
                           "interpolation=\"0\"/></track>"
                           "</tracks></sync>\n");
    const auto r =
        run_knot("tracks import-rocket '" + dir + "/extra.rocket' --out '" + dir + "/extra.tracks'",
                 "rocket_extra");
    CHECK(r.status == 0);
    CHECK(r.err.find("knot: note: Rocket track 'my.column' left out: the demo has no track of "
                     "that name\n") != std::string::npos);
    CHECK(r.err.find("knot: note: Rocket track 'bad name' left out: the demo has no track of "
                     "that name\n") != std::string::npos);
    CHECK(r.err.find("knot: note: Rocket tracks of 'mine' left out: the demo has no track of "
                     "that name\n") != std::string::npos);
    CHECK(r.err.find("is new") == std::string::npos);
    const auto check = run_knot("tracks check '" + dir + "/extra.tracks'", "rocket_extra_check");
    CHECK(check.status == 0);
    CHECK(check.out.rfind(dir + "/extra.tracks: OK, 47 tracks", 0) == 0);
    const TrackSet set = parse_file(dir + "/extra.tracks");
    REQUIRE(set.find("fade") >= 0);
    const Track& fade = set.tracks[static_cast<std::size_t>(set.find("fade"))];
    REQUIRE(fade.keys.size() == 1);
    CHECK(fade.keys[0].value[0] == 128); // 0.5 at q=8
}

TEST_CASE("export-rocket --track-files writes every .track file or none") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_all_or_none");
    // The last Rocket track's file (in the export's order) is a folder: it
    // cannot be written, and the 89 before it must not be left as half a set.
    std::filesystem::create_directories(dir + "/sync/sync_music.arp.pw.track");
    const auto r =
        run_knot("tracks export-rocket --track-files '" + dir + "/sync'", "rocket_all_or_none");
    CHECK(r.status == 1);
    CHECK(r.err.find("knot: cannot write " + dir +
                     "/sync/sync_music.arp.pw.track: Is a directory\n") != std::string::npos);
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/sync"))
        names.push_back(e.path().filename().string());
    CHECK(names == std::vector<std::string>{"sync_music.arp.pw.track"});

    std::filesystem::remove(dir + "/sync/sync_music.arp.pw.track");
    const auto ok =
        run_knot("tracks export-rocket --track-files '" + dir + "/sync'", "rocket_all_or_none");
    CHECK(ok.status == 0);
    CHECK(ok.out.rfind("wrote 90 .track files", 0) == 0);
}

TEST_CASE("import-rocket errors name the file (and the line) the Rocket track came from") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_origin");
    // light.dir.x turning 270 degrees between rows 0 and 10: more than an
    // angle segment may span.
    const std::string error = "error: track 'light.dir' key 0: angle segment to the next key "
                              "spans 270 degrees in dimension 1 (expected a span within -180 .. "
                              "179.995 degrees; add a key in between)\n";
    const std::string keys("\x02\x00\x00\x00"                      // two keys
                           "\x00\x00\x00\x00\x00\x00\x00\x00\x01"  // row 0: 0
                           "\x0a\x00\x00\x00\x00\x00\x87\x43\x01", // row 10: 270
                           22);
    knot::test::write_text(dir + "/sync_light.dir.x.track", keys);
    auto r = run_knot("tracks import-rocket '" + dir + "/sync_light.dir.x.track'",
                      "rocket_origin_track");
    CHECK(r.status == 1);
    CHECK(r.out.empty());
    CHECK(r.err.find("knot: " + dir + "/sync_light.dir.x.track: " + error +
                     "knot: 1 track could not be imported; nothing was written\n") !=
          std::string::npos);
    knot::test::write_text(dir + "/turn.rocket", "<sync>\n"
                                                 " <tracks>\n"
                                                 "  <track name=\"light.dir.x\">\n"
                                                 "   <key row=\"0\" value=\"0\" "
                                                 "interpolation=\"1\"/>\n"
                                                 "   <key row=\"10\" value=\"270\" "
                                                 "interpolation=\"1\"/>\n"
                                                 "  </track>\n"
                                                 " </tracks>\n"
                                                 "</sync>\n");
    r = run_knot("tracks import-rocket '" + dir + "/turn.rocket'", "rocket_origin_xml");
    CHECK(r.status == 1);
    CHECK(r.err.find("knot: " + dir + "/turn.rocket:3: " + error) != std::string::npos);
    // A track whose only key is past the frame limit (row 2^31 - 1, frame
    // 6442450941) keeps its own keys: two notes, no error.
    const std::string far("\x01\x00\x00\x00\xff\xff\xff\x7f\x00\x00\x80\x3f\x00", 13);
    knot::test::write_text(dir + "/sync_fade.track", far);
    r = run_knot("tracks import-rocket '" + dir + "/sync_fade.track' --out '" + dir + "/f.tracks'",
                 "rocket_origin_far");
    CHECK(r.status == 0);
    CHECK(r.err.find("knot: note: track 'fade' row 2147483647 is frame 6442450941, beyond the "
                     "frame limit 33554432: key left out\nknot: note: track 'fade' has no Rocket "
                     "key knot can use: it keeps its own keys\n") != std::string::npos);
    // Not counted again among the tracks the Rocket data had no keys for.
    const std::size_t others =
        parse_track_file(knot::test::dumped_tracks(), "demo").set.tracks.size() - 1;
    CHECK(r.err.find("knot: note: " + std::to_string(others) +
                     " tracks with no keys in the Rocket data kept their own keys\n") !=
          std::string::npos);
}

TEST_CASE("export-rocket --track-files never writes outside its folder") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_outside");
    const std::string out = dir + "/sync";
    struct Case {
        std::string prefix, err;
    };
    const Case cases[] = {
        {"../x", "knot: --prefix ../x puts .track files outside the --track-files folder (see "
                 "knot tracks export-rocket --help)\n"},
        {"a/../../x", "knot: --prefix a/../../x puts .track files outside the --track-files "
                      "folder (see knot tracks export-rocket --help)\n"},
        // Named as given, not path-encoded as Rocket names its files ('-' as "-2D").
        {"/knotabs/x", "knot: --prefix /knotabs/x puts .track files outside the --track-files "
                       "folder (see knot tracks export-rocket --help)\n"},
        {"/a-b/x", "knot: --prefix /a-b/x puts .track files outside the --track-files folder "
                   "(see knot tracks export-rocket --help)\n"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.prefix);
        const auto r =
            run_knot("tracks export-rocket --track-files '" + out + "' --prefix '" + c.prefix + "'",
                     "rocket_outside");
        CHECK(r.status == 2);
        CHECK(r.err == c.err);
        CHECK(r.out.empty());
    }
    // Nothing was written, inside or out.
    CHECK(std::distance(std::filesystem::directory_iterator(dir),
                        std::filesystem::directory_iterator()) == 0);

    // A prefix with a folder stays inside, and import reads it back with the same prefix.
    auto r = run_knot("tracks export-rocket --track-files '" + out + "' --prefix data/demo",
                      "rocket_prefix_folder");
    REQUIRE(r.status == 0);
    CHECK(r.out == "wrote 90 .track files (580 keys) into " + out + " as data/demo_NAME.track\n");
    REQUIRE(knot::test::exists(out + "/data/demo_fade.track"));
    REQUIRE(knot::test::exists(out + "/data/demo_morph.camera.pos.x.track"));
    r = run_knot("tracks import-rocket --prefix data/demo '" + out + "/data/demo_fade.track' '" +
                     out + "/data/demo_morph.camera.pos.x.track'",
                 "rocket_prefix_folder_back");
    CHECK(r.status == 0);
    CHECK(r.err == "knot: note: 45 tracks with no keys in the Rocket data kept their own keys\n");
}

TEST_CASE("export-rocket: the .track files are checked before FILE.rocket is written") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_order");
    knot::test::write_text(dir + "/file", "");
    auto r =
        run_knot("tracks export-rocket '" + dir + "/x.rocket' --track-files '" + dir + "/file'",
                 "rocket_order_file");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: cannot write " + dir + "/file: it is a file, not a folder\n");
    CHECK_FALSE(knot::test::exists(dir + "/x.rocket"));
    // A .track file that is the --tracks input is refused like any output.
    knot::test::write_text(dir + "/sync_fade.track", "track fade q=8\n  0 1\n");
    r = run_knot("tracks export-rocket --track-files '" + dir + "' --tracks '" + dir +
                     "/sync_fade.track'",
                 "rocket_order_input");
    CHECK(r.status == 2);
    CHECK(r.err == dir +
                       "/sync_fade.track: note: 1 of 47 tracks from this file (fade), the other 46 "
                       "built in (knot tracks list shows them all)\nknot: --track-files " +
                       dir + "/sync_fade.track is the input --tracks " + dir +
                       "/sync_fade.track: knot never writes over its inputs (see knot tracks "
                       "export-rocket --help)\n");
    CHECK(knot::test::read_file(dir + "/sync_fade.track") == "track fade q=8\n  0 1\n");
}

TEST_CASE("import-rocket: a project at another tempo is read on knot's timeline, with a note; a "
          "track given twice is an error") {
    const std::string dir = knot::test::fresh_dir("cmd_rocket_tempo");
    const std::string fade = "<track name=\"fade\"><key row=\"10\" value=\"0.5\" "
                             "interpolation=\"0\"/></track>";
    knot::test::write_text(dir + "/tempo.rocket",
                           "<rootElement><tracks rows=\"1000\" beatsPerMin=\"140\" "
                           "rowsPerBeat=\"4\">" +
                               fade + "</tracks></rootElement>\n");
    const auto r =
        run_knot("tracks import-rocket '" + dir + "/tempo.rocket' --out '" + dir + "/tempo.tracks'",
                 "rocket_tempo");
    CHECK(r.status == 0);
    CHECK(r.err.find("knot: note: " + dir +
                     "/tempo.rocket is set to 140 bpm, 4 rows a beat; its rows are read with the "
                     "timeline's, 125 bpm and 8 rows a beat\n") != std::string::npos);
    // Row 10 on knot's timeline (3 frames a row): frame 30.
    const TrackSet set = parse_file(dir + "/tempo.tracks");
    const Track& t = set.tracks[static_cast<std::size_t>(set.find("fade"))];
    REQUIRE(t.keys.size() == 1);
    CHECK(t.keys[0].frame == 30);
    CHECK(t.keys[0].value[0] == 128);

    // Knot's own tempo: no note. Only the bpm given: the note names the
    // timeline's rows a beat for the one it lacks.
    knot::test::write_text(dir + "/same.rocket",
                           "<rootElement><tracks beatsPerMin=\"125\" rowsPerBeat=\"8\">" + fade +
                               "</tracks></rootElement>\n");
    const auto same = run_knot("tracks import-rocket '" + dir + "/same.rocket'", "rocket_tempo");
    CHECK(same.status == 0);
    CHECK(same.err.find("is set to") == std::string::npos);
    knot::test::write_text(dir + "/bpm.rocket", "<rootElement><tracks beatsPerMin=\"90\">" + fade +
                                                    "</tracks></rootElement>\n");
    const auto bpm = run_knot("tracks import-rocket '" + dir + "/bpm.rocket'", "rocket_tempo");
    CHECK(bpm.err.find("bpm.rocket is set to 90 bpm, 8 rows a beat; its rows are read with the "
                       "timeline's, 125 bpm and 8 rows a beat\n") != std::string::npos);

    // The same Rocket track from two inputs (two projects, a project and a
    // .track file): which one is meant is not knot's guess. The second is
    // named by its line or its file, the first by where it was.
    knot::test::write_text(dir + "/again.rocket",
                           "<sync>\n <tracks>\n  " + fade + "\n </tracks>\n</sync>\n");
    knot::test::write_text(dir + "/sync_fade.track", std::string("\0\0\0\0", 4));
    const std::string cases[][3] = {
        {"same.rocket", "again.rocket:3", "same.rocket:1"},
        {"again.rocket", "sync_fade.track", "again.rocket:3"},
    };
    for (const auto& c : cases) {
        const std::string second = c[1].substr(0, c[1].find(':'));
        CAPTURE(second);
        const auto r = run_knot("tracks import-rocket '" + dir + "/" + c[0] + "' '" + dir + "/" +
                                    second + "' --out '" + dir + "/twice.tracks'",
                                "rocket_tempo");
        CHECK(r.status == 1);
        CHECK(r.err == "knot: " + dir + "/" + c[1] +
                           ": error: Rocket track 'fade' given twice (expected each track once; "
                           "the first is at " +
                           dir + "/" + c[2] + ")\n");
    }
    CHECK_FALSE(std::filesystem::exists(dir + "/twice.tracks"));
}
