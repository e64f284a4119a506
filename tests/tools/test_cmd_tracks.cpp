// `knot tracks dump|check|sample`, `knot plot` and `knot play`, and how every
// command that reads --tracks treats a malformed track file.

#include "effects/demo.hpp"
#include "splines/track.hpp"
#include "splines/track_file.hpp"
#include "tests/support/files.hpp"
#include "tests/support/mini_json.hpp"
#include "tests/support/rocket_editor.hpp"
#include "tests/tools/image.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <future>
#include <string>
#include <vector>

using namespace knot::test;

namespace {

const knot::TrackSet& builtin_tracks() {
    static const knot::ParsedTracks parsed =
        knot::parse_track_file(knot::default_tracks_text(), "builtin");
    REQUIRE(parsed.ok());
    return parsed.set;
}

const knot::Track& builtin(const std::string& name) {
    const int i = builtin_tracks().find(name);
    REQUIRE(i >= 0);
    return builtin_tracks().tracks[static_cast<std::size_t>(i)];
}

} // namespace

TEST_CASE("tracks dump: the built-in text, on stdout or atomically to a file") {
    const auto r = run_knot("tracks dump", "tracks_dump");
    CHECK(r.status == 0);
    CHECK(r.out == std::string(knot::default_tracks_text()));
    const std::string dir = fresh_dir("tracks_dump");
    CHECK(run_knot("tracks dump --out '" + dir + "/d.tracks'", "tracks_dump_file").status == 0);
    CHECK(read_file(dir + "/d.tracks") == r.out);
    const auto bad = run_knot("tracks dump --out /proc/knot.tracks", "tracks_dump_bad");
    CHECK(bad.status == 1);
    CHECK(line_count(bad.err) == 1);
    CHECK(bad.err.rfind("knot: ", 0) == 0);
}

TEST_CASE("tracks check: a good file gives one OK line with the counts") {
    const std::string dir = fresh_dir("tracks_check");
    write_text(dir + "/ok.tracks", dumped_tracks());
    const auto r = run_knot("tracks check '" + dir + "/ok.tracks'", "tracks_check_ok");
    CHECK(r.status == 0);
    std::size_t keys = 0;
    for (const auto& t : builtin_tracks().tracks)
        keys += t.keys.size();
    CHECK(r.out == dir + "/ok.tracks: OK, " + std::to_string(builtin_tracks().tracks.size()) +
                       " tracks, " + std::to_string(keys) + " keys\n");
    CHECK(r.err == "");
}

TEST_CASE("docs/tracks.md's example is a track file the demo takes") {
    const std::string doc = read_file(std::string(KNOT_TEST_DATA_DIR) + "/../docs/tracks.md");
    const std::size_t heading = doc.find("## An example");
    REQUIRE(heading != std::string::npos);
    const std::size_t open = doc.find("```\n", heading);
    REQUIRE(open != std::string::npos);
    const std::size_t close = doc.find("```", open + 4);
    REQUIRE(close != std::string::npos);
    const std::string dir = fresh_dir("tracks_doc_example");
    write_text(dir + "/example.tracks", doc.substr(open + 4, close - open - 4));
    const auto r = run_knot("tracks check '" + dir + "/example.tracks'", "tracks_doc_example");
    CHECK(r.status == 0);
    CHECK(r.out.rfind(dir + "/example.tracks: OK, 4 tracks, ", 0) == 0);
}

TEST_CASE("malformed track files: every command prints the error and changes nothing") {
    const std::vector<std::string> lines = split_lines(dumped_tracks());
    const int h = find_line(lines, "track fade ");
    REQUIRE(h >= 0);
    const std::string k0 =
        words(lines[static_cast<std::size_t>(h) + 1]).at(0); // the first key's frame
    const std::string l0 = std::to_string(h + 1), l1 = std::to_string(h + 2),
                      l2 = std::to_string(h + 3);
    const std::string c1 = std::to_string(4 + k0.size()); // column of the 1st word after "  FRAME "
    const std::string c2 = std::to_string(6 + k0.size()); // column of the 2nd word, one-letter 1st

    struct Case {
        const char* what;
        int line;         // 0-based line replaced
        std::string text; // its new text
        std::string err;  // the first line of stderr after "FILE:"
        bool prefix_only; // the message goes on (a list of names)
    };
    const std::string header = lines[static_cast<std::size_t>(h)];
    std::string renamed = header, bad_interp = header;
    renamed.replace(0, 10, "track fadee");
    bad_interp.replace(bad_interp.find("interp=") + 7, std::string::npos, "wobbly");
    const std::string interp_list =
        "step, linear, smooth, hermite, bezier, catmull-rom, tcb, auto-clamped or ramp";
    const Case cases[] = {
        {"unknown track", h, renamed,
         l0 + ":7: error: unknown track 'fadee' (expected one of fade, ", true},
        {"non-increasing key", h + 2, "  " + k0 + " 1",
         l2 + ":3: error: key frame " + k0 +
             " is not after the previous key (expected a frame greater than " + k0 + ")",
         false},
        {"value out of range", h + 1, "  " + k0 + " 200",
         l1 + ":" + c1 +
             ": error: value '200' out of the 16-bit range for q=8 (expected -128 .. 127.996)",
         false},
        {"wrong dimension count", h + 1, "  " + k0 + " 0 0",
         l1 + ":" + c2 + ": error: key has 2 values (expected 1 value, one per dimension)", false},
        {"unknown interpolation in a header", h, bad_interp,
         l0 + ":" + std::to_string(bad_interp.find("interp=") + 1) +
             ": error: unknown interpolation 'wobbly' (expected " + interp_list + ")",
         false},
        {"unknown interpolation in a key", h + 1, "  " + k0 + " 0 bogus",
         l1 + ":" + c2 + ": error: unknown interpolation 'bogus' (expected " + interp_list + ")",
         false},
        {"overshooting segment", h + 1, "  " + k0 + " 120 hermite 127 -127",
         l1 + ":3: error: segment to the next key overshoots the 16-bit range in dimension 1: "
              "reaches 128.965 "
              "(expected a curve within -128 .. 127.996; move the keys closer or use gentler "
              "tangents)",
         false},
    };
    const std::string dir = fresh_dir("tracks_bad");
    for (const auto& bc : cases) {
        const std::string what = bc.what;
        CAPTURE(what);
        std::vector<std::string> edited = lines;
        edited[static_cast<std::size_t>(bc.line)] = bc.text;
        const std::string file = dir + "/bad.tracks";
        write_text(file, join_lines(edited));
        const std::string expected = file + ":" + bc.err;

        const auto check = run_knot("tracks check '" + file + "'", "tracks_bad_check");
        CHECK(check.status == 1);
        CHECK(check.out == "");
        const std::string first = check.err.substr(0, check.err.find('\n'));
        if (bc.prefix_only)
            CHECK(first.rfind(expected, 0) == 0);
        else
            CHECK(first == expected);

        // The same first line from every command that takes --tracks, exit 1, nothing written.
        const std::string out_dir = dir + "/frames";
        const std::string plot = dir + "/plot.png";
        const std::string runs[] = {
            "render --out '" + out_dir + "' --from 0 --to 0 --tracks '" + file + "'",
            "tracks sample fade --to 3 --tracks '" + file + "'",
            "plot fade --out '" + plot + "' --tracks '" + file + "'",
            "play --frames 1 --tracks '" + file + "'",
        };
        for (const auto& args : runs) {
            CAPTURE(args);
            const auto r = run_knot(args, "tracks_bad_cmd");
            CHECK(r.status == 1);
            CHECK(r.out == "");
            CHECK(r.err.substr(0, r.err.find('\n')) == first);
            // One error is that one line; several end with their count.
            if (check.err.ends_with(": 1 error\n"))
                CHECK(r.err == first + "\n");
            else
                CHECK(r.err.find("knot: ") != std::string::npos);
        }
        CHECK(!exists(out_dir));
        CHECK(!exists(plot));
    }

    const auto missing = run_knot("tracks check '" + dir + "/none.tracks'", "tracks_missing");
    CHECK(missing.status == 1);
    CHECK(missing.err ==
          dir + "/none.tracks: error: cannot read the track file: No such file or directory\n" +
              dir + "/none.tracks: 1 error\n");
    // A folder, an endless device: refused at once, never read.
    const auto folder = run_knot("tracks check '" + dir + "'", "tracks_folder");
    CHECK(folder.status == 1);
    CHECK(folder.err ==
          dir + ": error: cannot read the track file: it is a folder\n" + dir + ": 1 error\n");
    const auto device =
        run_knot("render --tracks /dev/zero --to 0 --out '" + dir + "/dev'", "tracks_device");
    CHECK(device.status == 1);
    CHECK(device.err == "/dev/zero: error: cannot read the track file: it is not a regular file\n");
    CHECK(!exists(dir + "/dev"));
}

TEST_CASE("tracks sample: JSON values are the tracks' own evaluation") {
    const auto r = run_knot("tracks sample fade light.dir --from 10 --to 400", "tracks_sample");
    REQUIRE(r.status == 0);
    CHECK(r.err == "");
    const Json j = parse_json(r.out);
    CHECK(j["fps"].as_int() == 50);
    CHECK(j["frames"].size() == 2);
    CHECK(j["frames"][0].as_int() == 10);
    CHECK(j["frames"][1].as_int() == 400);
    CHECK(j["interp"].str == "spline");
    REQUIRE(j["tracks"].size() == 2);
    const char* names[] = {"fade", "light.dir"};
    for (std::size_t ti = 0; ti < 2; ++ti) {
        const Json& jt = j["tracks"][ti];
        const knot::Track& t = builtin(names[ti]);
        CHECK(jt["name"].str == names[ti]);
        CHECK(jt["dims"].as_int() == t.dims);
        CHECK(jt["q"].as_int() == t.q);
        REQUIRE(jt["keys"].size() == t.keys.size());
        REQUIRE(jt["modes"].size() == t.keys.size());
        for (std::size_t k = 0; k < t.keys.size(); ++k) {
            CHECK(jt["keys"][k].as_int() == t.keys[k].frame);
            CHECK(jt["modes"][k].str == knot::interp_name(t.keys[k].interp));
        }
        REQUIRE(jt["raw"].size() == 391);
        REQUIRE(jt["values"].size() == 391);
        std::size_t wrong = 0;
        for (knot::Frame f = 10; f <= 400; ++f) {
            const knot::TrackValue v = knot::sample(t, f, knot::EvalMode::spline);
            const Json& raw = jt["raw"][static_cast<std::size_t>(f - 10)];
            const Json& val = jt["values"][static_cast<std::size_t>(f - 10)];
            if (raw.size() != static_cast<std::size_t>(t.dims) || val.size() != raw.size()) ++wrong;
            for (int d = 0; d < t.dims && d < static_cast<int>(raw.size()); ++d) {
                wrong +=
                    raw[static_cast<std::size_t>(d)].as_int() != v[static_cast<std::size_t>(d)];
                wrong += val[static_cast<std::size_t>(d)].num !=
                         knot::to_real(t, v[static_cast<std::size_t>(d)]);
            }
        }
        CHECK(wrong == 0);
    }
}

TEST_CASE("tracks sample: linear and spline agree at every key frame of every track") {
    const auto s = run_knot("tracks sample", "tracks_sample_spline");
    const auto l = run_knot("tracks sample --interp linear", "tracks_sample_linear");
    REQUIRE(s.status == 0);
    REQUIRE(l.status == 0);
    const Json js = parse_json(s.out), jl = parse_json(l.out);
    CHECK(jl["interp"].str == "linear");
    REQUIRE(js["tracks"].size() == builtin_tracks().tracks.size());
    REQUIRE(jl["tracks"].size() == js["tracks"].size());
    std::size_t keys = 0, differ_at_keys = 0, differ_between = 0, linear_modes_wrong = 0;
    for (std::size_t i = 0; i < js["tracks"].size(); ++i) {
        const Json& a = js["tracks"][i];
        const Json& b = jl["tracks"][i];
        for (std::size_t k = 0; k < a["keys"].size(); ++k) {
            const std::size_t f = static_cast<std::size_t>(a["keys"][k].as_int());
            ++keys;
            for (std::size_t d = 0; d < a["raw"][f].size(); ++d)
                differ_at_keys += a["raw"][f][d].as_int() != b["raw"][f][d].as_int();
            const std::string& m = b["modes"][k].str;
            linear_modes_wrong += m != "linear" && m != "step";
        }
        for (std::size_t f = 0; f < a["raw"].size(); ++f)
            for (std::size_t d = 0; d < a["raw"][f].size(); ++d)
                differ_between += a["raw"][f][d].as_int() != b["raw"][f][d].as_int();
    }
    CHECK(keys > 0);
    CHECK(differ_at_keys == 0);
    CHECK(linear_modes_wrong == 0);
    CHECK(differ_between > 0);
}

TEST_CASE("tracks sample --csv: a header row, then one row per frame") {
    const auto r = run_knot("tracks sample fade light.dir --from 5 --to 9 --csv --interp linear",
                            "tracks_csv");
    REQUIRE(r.status == 0);
    const auto rows = split_lines(r.out);
    REQUIRE(rows.size() == 6);
    CHECK(rows[0] == "frame,fade,light.dir[0],light.dir[1]");
    const knot::Track& fade = builtin("fade");
    const knot::Track& light = builtin("light.dir");
    for (int f = 5; f <= 9; ++f) {
        const auto lv = knot::sample(light, f, knot::EvalMode::linear);
        std::vector<std::string> got;
        std::string cell;
        for (char ch : rows[static_cast<std::size_t>(f - 4)] + ",") {
            if (ch == ',') {
                got.push_back(cell);
                cell.clear();
            } else
                cell += ch;
        }
        REQUIRE(got.size() == 4);
        CHECK(std::stoi(got[0]) == f);
        CHECK(std::strtod(got[1].c_str(), nullptr) ==
              knot::to_real(fade, knot::sample(fade, f, knot::EvalMode::linear)[0]));
        CHECK(std::strtod(got[2].c_str(), nullptr) == knot::to_real(light, lv[0]));
        CHECK(std::strtod(got[3].c_str(), nullptr) == knot::to_real(light, lv[1]));
    }
}

TEST_CASE("tracks sample: an unknown track name or a bad range exits 2 with one line") {
    const auto r = run_knot("tracks sample fade no.such.track", "tracks_sample_unknown");
    CHECK(r.status == 2);
    CHECK(r.out == "");
    CHECK(r.err == "knot: unknown track 'no.such.track' (knot tracks list names them all) "
                   "(see knot tracks sample --help)\n");
    for (const char* args : {"tracks sample --from 9 --to 3", "tracks sample --interp cubic",
                             "tracks sample --bogus", "tracks", "tracks check"}) {
        CAPTURE(args);
        const auto b = run_knot(args, "tracks_sample_bad");
        CHECK(b.status == 2);
        CHECK(line_count(b.err) == 1);
        CHECK(b.err.rfind("knot: ", 0) == 0);
    }
}

TEST_CASE("plot: a PNG of 960x540 per dimension, and one-line errors") {
    const std::string dir = fresh_dir("plot");
    const auto r =
        run_knot("plot fade --out '" + dir + "/fade.png' --from 0 --to 400", "plot_fade");
    REQUIRE(r.status == 0);
    CHECK(png_size(read_file(dir + "/fade.png")) == Size{960, 540});
    const Image img = load_png(dir + "/fade.png");
    CHECK(img.w == 960);
    CHECK(distinct_colours(img) >= 8);
    // Both paths are drawn in their own colours.
    std::size_t linear = 0, spline = 0;
    for (auto p : img.px) {
        linear += p == 0xff8c28u;
        spline += p == 0x3cc8ffu;
    }
    CHECK(linear > 100);
    CHECK(spline > 100);

    REQUIRE(run_knot("plot fade light.dir --out '" + dir + "/two.png'", "plot_two").status == 0);
    CHECK(png_size(read_file(dir + "/two.png")) == Size{960, 3 * 540});

    const auto unknown = run_knot("plot nope --out '" + dir + "/x.png'", "plot_unknown");
    CHECK(unknown.status == 2);
    CHECK(unknown.err == "knot: unknown track 'nope' (knot tracks list names them all) (see "
                         "knot plot --help)\n");
    const auto none = run_knot("plot --out '" + dir + "/x.png'", "plot_none");
    CHECK(none.status == 2);
    CHECK(none.err == "knot: missing <names> (see knot plot --help)\n");
    CHECK(run_knot("tracks check -- a b", "check_dashdash").err ==
          "knot: unexpected argument 'b' (see knot tracks check --help)\n");
    // A mistyped option beside a missing name: the typo is what to say.
    CHECK(run_knot("plot --frm 3", "plot_typo").err ==
          "knot: unknown option '--frm' (see knot plot --help)\n");
    const auto unwritable = run_knot("plot fade --out /proc/knot.png", "plot_unwritable");
    CHECK(unwritable.status == 1);
    CHECK(line_count(unwritable.err) == 1);
    CHECK(!exists(dir + "/x.png"));
}

TEST_CASE(
    "play: a few frames under SDL's dummy video driver, or a clear refusal without the player") {
    ::setenv("SDL_VIDEODRIVER", "dummy", 1);
    ::setenv("SDL_AUDIODRIVER", "dummy", 1);
    const auto r = run_knot("play --frames 5", "play_dummy");
    // The binary says whether it has the player; the tests need no macro of their own.
    const bool has_player =
        run_knot("--version", "version").out.find("with the SDL2 player") != std::string::npos;
    if (has_player) {
        CHECK(r.status == 0);
        CHECK(r.err ==
              "knot play: no audio device (SDL audio driver 'dummy'): playing silently at 50 Hz\n");
        // A --shots folder a file stands in the way of: told at the start,
        // not at the first S.
        const std::string plain = fresh_dir("play_shots") + "/plain";
        write_text(plain, "x");
        const auto shots = run_knot("play --frames 1 --shots '" + plain + "/sub'", "play_shots");
        CHECK(shots.status == 1);
        CHECK(shots.err ==
              "knot: --shots " + plain + "/sub: " + plain + " is a file, not a folder\n");
        const auto bad = run_knot("play --scale 0", "play_bad_scale");
        CHECK(bad.status == 2);
        CHECK(bad.err ==
              "knot: bad --scale '0': expected a whole number 1..16 (see knot play --help)\n");
        ::setenv("SDL_VIDEODRIVER", "no-such-driver", 1);
        const auto nodisplay = run_knot("play --frames 5", "play_nodisplay");
        CHECK(nodisplay.status == 1);
        CHECK(line_count(nodisplay.err) == 1);
        CHECK(nodisplay.err.find("knot render") != std::string::npos);
        // No display at all and no driver asked for: SDL would fall back to its
        // offscreen driver; knot must refuse instead of playing into nothing.
        ::unsetenv("SDL_VIDEODRIVER");
        const auto headless =
            run_knot_env("env -u DISPLAY -u WAYLAND_DISPLAY", "play --frames 5", "play_headless");
        CHECK(headless.status == 1);
        CHECK(headless.err ==
              "knot: no display to open a window on (DISPLAY and WAYLAND_DISPLAY are "
              "unset); `knot render` writes the frames to PNG instead\n");
        // A display named but not there: one line naming it (not "unset").
        const auto absent = run_knot_env("env -u WAYLAND_DISPLAY DISPLAY=:77", "play --frames 5",
                                         "play_absent_display");
        CHECK(absent.status == 1);
        CHECK(absent.err == "knot: cannot open a window on DISPLAY=:77 (x11 not available); "
                            "without a display, `knot render` writes the frames to PNG\n");
    } else {
        CHECK(r.status == 1);
        CHECK(r.err.find("knot render") != std::string::npos);
    }
    ::unsetenv("SDL_VIDEODRIVER");
    ::unsetenv("SDL_AUDIODRIVER");
}

TEST_CASE("play --frames ends while the demo is paused: an editor that connects and pauses it") {
    const bool has_player =
        run_knot("--version", "version").out.find("with the SDL2 player") != std::string::npos;
    if (!has_player) return;
    // The editor pauses the demo, so the frame never changes. Each frame
    // period of a paused frame on screen counts: the run ends instead of
    // waiting forever (the timeout only bounds a failure).
    ScriptedEditor editor;
    const std::string port = std::to_string(editor.port());
    auto run = std::async(std::launch::async, [port] {
        return run_knot_env("env SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy timeout 120",
                            "play --frames 5 --rocket 127.0.0.1:" + port, "play_still");
    });
    bool accepted = false;
    for (int i = 0; i < 30 && !accepted; ++i) // up to a minute for a slow (sanitizer) start
        accepted = editor.accept([] {});
    REQUIRE(accepted);
    CHECK(editor.read(19, [] {}) ==
          std::vector<std::uint8_t>({'h', 'e', 'l', 'l', 'o', ',', ' ', 's', 'y', 'n', 'c', 't',
                                     'r', 'a', 'c', 'k', 'e', 'r', '!'}));
    editor.write("hello, demo!");
    editor.write(ScriptedEditor::pause(true));
    const auto r = run.get();
    CHECK(r.status == 0);
    CHECK(r.err.find("knot play: rocket: connected to 127.0.0.1:" + port + ", asked for ") !=
          std::string::npos);
}

TEST_CASE("knot --help and every command's --help describe the commands") {
    const auto top = run_knot("--help", "help_top");
    CHECK(top.status == 0);
    for (const char* cmd : {"play", "render", "plot", "tracks", "spline", "bench"})
        CHECK(top.out.find(std::string("  ") + cmd + " ") != std::string::npos);
    struct Case {
        const char* cmd;
        const char* flag;
    };
    for (const Case& c :
         {Case{"render", "--y4m"}, Case{"render", "--compare"}, Case{"play", "--scale"},
          Case{"play", "F11"}, Case{"plot", "--from"}, Case{"tracks sample", "--csv"},
          Case{"tracks dump", "--out"}, Case{"tracks check", "file"}}) {
        CAPTURE(c.cmd);
        const auto h = run_knot(std::string(c.cmd) + " --help", "help_cmd");
        CHECK(h.status == 0);
        CHECK(h.out.find(c.flag) != std::string::npos);
    }
}

TEST_CASE("bare knot prints its version and the commands; --version the version; errors name the "
          "subcommand") {
    const auto bare = run_knot("", "bare");
    CHECK(bare.status == 0);
    CHECK(bare.out.rfind("knot 0.1.0 (with", 0) == 0);
    CHECK(bare.out.find("Usage: knot [OPTIONS] SUBCOMMAND") != std::string::npos);
    CHECK(bare.out.find("render") != std::string::npos);
    const auto version = run_knot("--version", "version");
    CHECK(version.status == 0);
    CHECK(line_count(version.out) == 1);
    CHECK(version.out.rfind("knot 0.1.0 (with", 0) == 0);
    const auto nested = run_knot("tracks check x --bogus", "nested_hint");
    CHECK(nested.status == 2);
    CHECK(nested.err == "knot: unknown option '--bogus' (see knot tracks check --help)\n");
}

TEST_CASE("a word that is no command, a missing command: the line says which commands there are") {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"rendr", "knot: unknown command 'rendr' (one of play, render, plot, tracks, spline, "
                  "bench) (see knot --help)\n"},
        {"--bogus", "knot: unknown option '--bogus' (see knot --help)\n"},
        {"tracks", "knot: knot tracks needs a command: one of dump, list, check, sample, "
                   "export-rocket, import-rocket (see knot tracks --help)\n"},
        {"tracks chek x", "knot: unknown command 'chek' (one of dump, list, check, sample, "
                          "export-rocket, import-rocket) (see knot tracks --help)\n"},
        {"tracks --bogus", "knot: unknown option '--bogus' (see knot tracks --help)\n"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.first);
        const auto r = run_knot(c.first, "unknown_command");
        CHECK(r.status == 2);
        CHECK(r.err == c.second);
        CHECK(r.out == "");
    }
}

TEST_CASE("tracks sample: an orientation track is kind orientation, dims 4, q 14, raw [w,x,y,z]") {
    const auto r =
        run_knot("tracks sample morph.rot fade --from 2200 --to 2330", "tracks_sample_orientation");
    REQUIRE(r.status == 0);
    const Json j = parse_json(r.out);
    const Json& jt = j["tracks"][0];
    CHECK(jt["kind"].str == "orientation");
    CHECK(j["tracks"][1]["kind"].str == "plain");
    CHECK(jt["dims"].as_int() == 4);
    CHECK(jt["q"].as_int() == 14);
    const knot::Track& t = builtin("morph.rot");
    REQUIRE(jt["raw"].size() == 131);
    std::size_t wrong = 0;
    for (knot::Frame f = 2200; f <= 2330; ++f) {
        const knot::TrackValue v = knot::sample(t, f, knot::EvalMode::spline);
        const Json& raw = jt["raw"][static_cast<std::size_t>(f - 2200)];
        const Json& val = jt["values"][static_cast<std::size_t>(f - 2200)];
        REQUIRE(raw.size() == 4);
        double norm = 0;
        for (std::size_t d = 0; d < 4; ++d) {
            wrong += raw[d].as_int() != v[d];
            wrong += val[d].num != v[d] / 16384.0;
            norm += val[d].num * val[d].num;
        }
        wrong += std::fabs(std::sqrt(norm) - 1) > 1.0 / 4096;
    }
    CHECK(wrong == 0);
    // The first key is the identity: yaw pitch roll 0 0 0.
    CHECK(jt["raw"][0][0].as_int() == 16384);
    CHECK(jt["raw"][0][1].as_int() == 0);
}

TEST_CASE(
    "plot: a constant track is one flat line, mid-panel; more than 32 dimensions are refused") {
    const std::string dir = fresh_dir("plot_flat");
    // fade with one key: 0.5 at every frame, both paths.
    std::vector<std::string> lines = split_lines(dumped_tracks());
    const auto [start, end] = track_lines(lines, "fade");
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(start + 1),
                lines.begin() + static_cast<std::ptrdiff_t>(end));
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(start + 1), "  0 0.5");
    write_text(dir + "/flat.tracks", join_lines(lines));
    const auto r = run_knot("plot fade --from 0 --to 99 --tracks '" + dir +
                                "/flat.tracks' --out '" + dir + "/flat.png'",
                            "plot_flat");
    REQUIRE(r.status == 0);
    const Image img = load_png(dir + "/flat.png");
    REQUIRE(img.w == 960);
    REQUIRE(img.px.size() == 960u * 540u);
    // Every pixel of either path's colour in the value panel (rows 40..319,
    // below the title and its legend) lies on one row or two (the line's
    // width), across most of the width, in the middle of the panel: the axis
    // is 0.5 less and more 10% (0.45 .. 0.55, its labels 0.46 .. 0.54).
    int top = 540, bottom = -1, drawn = 0;
    for (int y = 40; y < 320; ++y)
        for (int x = 0; x < 960; ++x) {
            const auto p = img.px[static_cast<std::size_t>(y) * 960 + static_cast<std::size_t>(x)];
            if (p != 0xff8c28u && p != 0x3cc8ffu) continue;
            top = std::min(top, y);
            bottom = std::max(bottom, y);
            ++drawn;
        }
    CHECK(drawn > 600);
    CHECK(bottom - top <= 1);
    CHECK(std::abs((top + bottom) / 2 - 180) <= 14); // the middle tenth of 40..319
    std::string names;
    for (int i = 0; i < 17; ++i)
        names += "light.dir "; // 2 dimensions each: 34
    const auto many = run_knot("plot " + names + "--out '" + dir + "/many.png'", "plot_flat");
    CHECK(many.status == 2);
    CHECK(many.err == "knot: too many panels: 34 dimensions, at most 32 in one plot (see knot plot "
                      "--help)\n");
    CHECK(!exists(dir + "/many.png"));
}

TEST_CASE("plot: an orientation track is one pair, its angular speed for both paths") {
    const std::string dir = fresh_dir("plot_orientation");
    const auto r = run_knot("plot morph.rot fade --out '" + dir + "/rot.png' --from 2200 --to 2899",
                            "plot_orientation");
    REQUIRE(r.status == 0);
    CHECK(png_size(read_file(dir + "/rot.png")) == Size{960, 2 * 540});
    const Image img = load_png(dir + "/rot.png");
    std::size_t linear = 0, spline = 0;
    for (std::size_t i = 0; i < img.px.size() / 2; ++i) { // the orientation pair only
        linear += img.px[i] == 0xff8c28u;
        spline += img.px[i] == 0x3cc8ffu;
    }
    CHECK(linear > 500);
    CHECK(spline > 500);
}

TEST_CASE("plot: PNG only, and one track's default range is its own keys plus a margin") {
    const std::string dir = fresh_dir("plot_range");
    const auto svg = run_knot("plot fade --out '" + dir + "/x.svg'", "plot_svg");
    CHECK(svg.status == 2);
    CHECK(svg.err ==
          "knot: --out " + dir +
              "/x.svg: knot plot writes PNG only (name the file .png) (see knot plot --help)\n");
    CHECK(!exists(dir + "/x.svg"));
    // torus.camera.zoom's keys, read from the dumped file: the first and last key frames.
    const std::vector<std::string> lines = split_lines(dumped_tracks());
    const int start = find_line(lines, "track torus.camera.zoom ");
    REQUIRE(start >= 0);
    int first = -1, last_key = -1;
    for (std::size_t i = static_cast<std::size_t>(start) + 1;
         i < lines.size() && lines[i].rfind("  ", 0) == 0; ++i) {
        const int f = std::stoi(words(lines[i])[0]);
        if (first < 0) first = f;
        last_key = f;
    }
    const int margin = std::max(10, (last_key - first) / 20); // the documented margin
    const auto r = run_knot("plot torus.camera.zoom --out '" + dir + "/z.png'", "plot_range");
    CHECK(r.status == 0);
    CHECK(r.out == "knot plot: " + dir + "/z.png (960x540, frames " +
                       std::to_string(first - margin) + ".." + std::to_string(last_key + margin) +
                       ")\n");
    // One end given: the other is still the keys' (it was the demo's edge).
    const auto from = run_knot("plot torus.camera.zoom --from " + std::to_string(first + 100) +
                                   " --out '" + dir + "/z.png'",
                               "plot_from");
    CHECK(from.out == "knot plot: " + dir + "/z.png (960x540, frames " +
                          std::to_string(first + 100) + ".." + std::to_string(last_key + margin) +
                          ")\n");
    const auto to = run_knot("plot torus.camera.zoom --to " + std::to_string(last_key - 100) +
                                 " --out '" + dir + "/z.png'",
                             "plot_to");
    CHECK(to.out == "knot plot: " + dir + "/z.png (960x540, frames " +
                        std::to_string(first - margin) + ".." + std::to_string(last_key - 100) +
                        ")\n");
    // The keys' end on the wrong side of the given one: the demo's edge.
    const auto before =
        run_knot("plot torus.camera.zoom --to " + std::to_string(first - margin - 5) + " --out '" +
                     dir + "/z.png'",
                 "plot_before");
    CHECK(before.out == "knot plot: " + dir + "/z.png (960x540, frames 0.." +
                            std::to_string(first - margin - 5) + ")\n");
    // ... and there, no key of the track in sight: said so.
    CHECK(before.err == "knot plot: note: track 'torus.camera.zoom' has no key within frames 0.." +
                            std::to_string(first - margin - 5) + " (its keys: frames " +
                            std::to_string(first) + ".." + std::to_string(last_key) + ")\n");
    // One frame is no plot: a usage error, not a picture with one pixel of curve.
    const auto one = run_knot(
        "plot torus.camera.zoom --from 800 --to 800 --out '" + dir + "/one.png'", "plot_one");
    CHECK(one.status == 2);
    CHECK(one.err == "knot: a plot needs two frames or more, not frame 800 alone (see knot plot "
                     "--help)\n");
    CHECK(!exists(dir + "/one.png"));
    // Keys all past the demo's end (a track file may hold them): the note says where they are.
    write_text(dir + "/late.tracks", "track fade q=8\n  5000 1\n  6000 0\n");
    const auto late = run_knot(
        "plot fade --tracks '" + dir + "/late.tracks' --out '" + dir + "/late.png'", "plot_late");
    CHECK(late.status == 0);
    CHECK(late.err.find("knot plot: note: track 'fade' has no key within frames 4687..4749 (its "
                        "keys: frames 5000..6000)\n") != std::string::npos);
}
