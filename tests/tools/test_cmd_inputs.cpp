// What knot takes from the user: empty values are usage errors, kernel files
// are refused before reading, and a --tracks file gives any of the demo's
// tracks (the rest stay the built-in ones), which `tracks list` shows.
#include "effects/demo.hpp"
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace knot::test;

TEST_CASE("an empty value is a usage error, for options and positionals alike") {
    struct Case {
        std::string args, err;
    };
    const Case cases[] = {
        {"tracks check ''", "knot: empty value for <file> (see knot tracks check --help)\n"},
        {"render --tracks ''", "knot: empty value for --tracks (see knot render --help)\n"},
        {"render --from ''", "knot: empty value for --from (see knot render --help)\n"},
        {"render --y4m ''", "knot: empty value for --y4m (see knot render --help)\n"},
        {"tracks dump --out ''", "knot: empty value for --out (see knot tracks dump --help)\n"},
        {"plot fade --out ''", "knot: empty value for --out (see knot plot --help)\n"},
        {"tracks sample ''", "knot: empty value for <names> (see knot tracks sample --help)\n"},
        {"play --tracks ''", "knot: empty value for --tracks (see knot play --help)\n"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot(c.args, "empty_value");
        CHECK(r.status == 2);
        CHECK(r.out == "");
        CHECK(r.err == c.err);
    }
}

TEST_CASE("kernel files (/proc, /sys) are refused before they are read") {
    // /proc/kmsg blocks a reader forever: refused without reading, so this returns.
    for (const std::string path :
         {"/proc/kmsg", "/proc/self/status", "/sys/kernel/mm/transparent_hugepage/enabled"}) {
        CAPTURE(path);
        const auto r = run_knot("tracks check " + path, "kernel_file");
        CHECK(r.status == 1);
        const std::string why = exists(path) ? "it is a kernel file (/proc, /sys), not a track file"
                                             : "No such file or directory";
        CHECK(r.err ==
              path + ": error: cannot read the track file: " + why + "\n" + path + ": 1 error\n");
    }
    const auto render =
        run_knot("render --tracks /proc/kmsg --from 0 --to 0", "kernel_file_render");
    CHECK(render.status == 1);
    CHECK(render.err == "/proc/kmsg: error: cannot read the track file: it is a kernel file "
                        "(/proc, /sys), not a track file\n");
}

TEST_CASE("a track or music file over its size limit is refused before it is read") {
    // Sparse files: a byte past each limit costs no disk.
    const std::string dir = fresh_dir("too_large");
    const auto sparse = [&](const std::string& name, std::uintmax_t size) {
        const std::string path = dir + "/" + name;
        write_text(path, "");
        std::filesystem::resize_file(path, size);
        return path;
    };
    const std::string tracks = sparse("big.tracks", (std::uintmax_t{16} << 20) + 1);
    const auto t = run_knot("tracks check '" + tracks + "'", "too_large");
    CHECK(t.status == 1);
    CHECK(t.err == tracks + ": error: cannot read the track file: it is larger than 16 MiB\n" +
                       tracks + ": 1 error\n");
    // Exactly at the limit is read: 16 MiB of zero bytes, no text.
    const std::string at_limit = sparse("limit.tracks", std::uintmax_t{16} << 20);
    CHECK(run_knot("tracks check '" + at_limit + "'", "too_large").err ==
          at_limit + ":1:1: error: not a text file: a NUL byte (expected UTF-8 text)\n" + at_limit +
              ": 1 error\n");
    const std::string music = sparse("big.wav", (std::uintmax_t{128} << 20) + 1);
    const auto m = run_knot(
        "render --from 0 --to 0 --music '" + music + "' --wav '" + dir + "/o.wav'", "too_large");
    CHECK(m.status == 1);
    CHECK(m.err == "knot: " + music + ": cannot read the music file: it is larger than 128 MiB\n");
    CHECK_FALSE(std::filesystem::exists(dir + "/o.wav"));
}

TEST_CASE("a --tracks file overrides only the tracks it gives; a note says which came from where") {
    const std::string dir = fresh_dir("partial_tracks");
    const std::string fade = "track fade dims=1 q=8 interp=linear\n  0 0.25\n  3449 0.25\n";
    write_text(dir + "/part.tracks", fade);
    const int total = static_cast<int>(knot::demo_requirements().size());
    const std::string note = dir + "/part.tracks: note: 1 of " + std::to_string(total) +
                             " tracks from this file (fade), the other " +
                             std::to_string(total - 1) +
                             " built in (knot tracks list shows them all)\n";
    const auto check = run_knot("tracks check '" + dir + "/part.tracks'", "partial_check");
    CHECK(check.status == 0);
    CHECK(check.out == dir + "/part.tracks: OK, 1 track, 2 keys\n" + note);

    // The same frame as a full file whose fade track is the partial file's.
    std::vector<std::string> lines = split_lines(dumped_tracks());
    const auto [start, end] = track_lines(lines, "fade");
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(start),
                lines.begin() + static_cast<std::ptrdiff_t>(end));
    const std::vector<std::string> fade_lines = split_lines(fade);
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(start), fade_lines.begin(),
                 fade_lines.end());
    write_text(dir + "/full.tracks", join_lines(lines));
    const auto part = run_knot("render --from 300 --to 300 --tracks '" + dir +
                                   "/part.tracks' --out '" + dir + "/p'",
                               "partial_render");
    CHECK(part.status == 0);
    CHECK(part.err == note);
    const auto full = run_knot("render --from 300 --to 300 --tracks '" + dir +
                                   "/full.tracks' --out '" + dir + "/f'",
                               "partial_render_full");
    CHECK(full.status == 0);
    CHECK(full.err == ""); // every track from the file: nothing to say
    CHECK(run_knot("render --from 300 --to 300 --out '" + dir + "/b'", "partial_render_builtin")
              .status == 0);
    const std::string frame = "/frame_00300.png";
    CHECK(read_file(dir + "/p" + frame) == read_file(dir + "/f" + frame));
    CHECK(read_file(dir + "/p" + frame) !=
          read_file(dir + "/b" + frame)); // the fade really came from the file

    // Errors in the tracks a file gives are still errors; unknown names too.
    write_text(dir + "/bad.tracks", "track fade dims=2 q=8\n  0 1 1\ntrack nope\n  0 1\n");
    const auto bad = run_knot("tracks check '" + dir + "/bad.tracks'", "partial_bad");
    CHECK(bad.status == 1);
    CHECK(line_count(bad.err) == 3);
    CHECK(bad.err.find("track 'fade' has dims=2 (expected dims=1 for this track)") !=
          std::string::npos);
    CHECK(bad.err.find("unknown track 'nope'") != std::string::npos);

    write_text(dir + "/empty.tracks", "# nothing yet\n");
    const auto empty = run_knot("tracks check '" + dir + "/empty.tracks'", "partial_empty");
    CHECK(empty.status == 0);
    CHECK(empty.out == dir + "/empty.tracks: OK, 0 tracks, 0 keys\n" + dir +
                           "/empty.tracks: note: no tracks in this file; all " +
                           std::to_string(total) + " are the built-in ones\n");
}

TEST_CASE("tracks list: every track the demo reads, with dims, unit, scene and key count") {
    const auto r = run_knot("tracks list", "tracks_list");
    CHECK(r.status == 0);
    const std::vector<std::string> lines = split_lines(r.out);
    REQUIRE(lines.size() == knot::demo_requirements().size() + 1);
    CHECK(words(lines[0]) == std::vector<std::string>{"track", "dims", "unit", "scene", "keys"});
    // fade: demo-wide, a factor, and its keys as the built-in file has them.
    const std::vector<std::string> dumped = split_lines(dumped_tracks());
    const int start = find_line(dumped, "track fade ");
    REQUIRE(start >= 0);
    int keys = 0;
    for (std::size_t i = static_cast<std::size_t>(start) + 1;
         i < dumped.size() && dumped[i].rfind("  ", 0) == 0; ++i)
        ++keys;
    const int fade = find_line(lines, "fade ");
    REQUIRE(fade >= 0);
    CHECK(words(lines[static_cast<std::size_t>(fade)]) ==
          std::vector<std::string>{"fade", "1", "factor", "(all)", std::to_string(keys)});
    const int rot = find_line(lines, "torus.rot ");
    REQUIRE(rot >= 0);
    CHECK(words(lines[static_cast<std::size_t>(rot)])[2] == "degrees");
    CHECK(words(lines[static_cast<std::size_t>(rot)])[3] == "torus");

    const std::string dir = fresh_dir("tracks_list");
    write_text(dir + "/part.tracks", "track fade dims=1 q=8\n  0 1\n");
    const auto from =
        run_knot("tracks list --tracks '" + dir + "/part.tracks'", "tracks_list_from");
    CHECK(from.status == 0);
    CHECK(from.err.empty()); // the table says where each track is from: no note besides
    const std::vector<std::string> rows = split_lines(from.out);
    REQUIRE(rows.size() == knot::demo_requirements().size() + 1);
    CHECK(words(rows[0]).back() == "from");
    for (std::size_t i = 1; i < rows.size(); ++i)
        CHECK(words(rows[i]).back() == (words(rows[i])[0] == "fade" ? "file" : "built-in"));
}

TEST_CASE("scripts/demo: --help is its own, and an unknown option is refused before any build") {
    const std::string script = std::string(KNOT_TEST_DATA_DIR) + "/../scripts/demo";
    const std::string out = knot::test::output_dir() + "/demo_script";
    std::system(("env -u DISPLAY -u WAYLAND_DISPLAY '" + script + "' --help >'" + out +
                 ".out' 2>'" + out + ".err'")
                    .c_str());
    CHECK(read_file(out + ".out").rfind("Usage: scripts/demo [--interp spline|linear]", 0) == 0);
    CHECK(read_file(out + ".out").find("out/frames") != std::string::npos);
    CHECK(read_file(out + ".err") == "");
    const int raw =
        std::system(("'" + script + "' --scale >'" + out + ".out' 2>'" + out + ".err'").c_str());
    CHECK(WEXITSTATUS(raw) == 2);
    CHECK(read_file(out + ".err") ==
          "scripts/demo: --scale needs a value (see scripts/demo --help)\n");
}
