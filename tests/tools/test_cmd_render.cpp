// `knot render`: frames on disk, linear against spline, --compare, --tracks,
// y4m output and every argument error. A handful of frames per run.

#include "effects/demo.hpp"
#include "tests/support/files.hpp"
#include "tests/tools/image.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/y4m.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

using namespace knot::test;

namespace {

std::string frame_path(const std::string& dir, int f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "/frame_%05d.png", f);
    return dir + buf;
}

// A frame in the middle of the second scene: between keys of its tracks.
int mid_frame() {
    const auto& s = knot::demo_scenes().at(1);
    return (s.first + s.last) / 2;
}

// Renders one frame with extra flags and returns the PNG file's bytes.
std::string render_one(int frame, const std::string& flags, const std::string& tag) {
    const std::string dir = fresh_dir(tag);
    const auto r = run_knot("render --out '" + dir + "' --from " + std::to_string(frame) +
                                " --to " + std::to_string(frame) + " --jobs 1 " + flags,
                            tag);
    REQUIRE(r.status == 0);
    return read_file(frame_path(dir, frame));
}

} // namespace

TEST_CASE("render: a few frames, each a 320x200 PNG with a real picture") {
    const int m = mid_frame();
    const std::string dir = fresh_dir("render_few");
    const auto r = run_knot("render --out '" + dir + "' --from " + std::to_string(m) + " --to " +
                                std::to_string(m + 3),
                            "render_few");
    REQUIRE(r.status == 0);
    CHECK(r.err == ""); // no progress bar: stderr is not a terminal
    CHECK(line_count(r.out) == 1);
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file();
    CHECK(files == 4);
    for (int f = m; f <= m + 3; ++f) {
        CAPTURE(f);
        CHECK(png_size(read_file(frame_path(dir, f))) == Size{320, 200});
        const Image img = load_png(frame_path(dir, f));
        CHECK(img.w == 320);
        CHECK(img.h == 200);
        CHECK(distinct_colours(img) > 32);
    }
}

TEST_CASE("render: --step, and --jobs does not change a single byte") {
    const int m = mid_frame();
    const std::string a = fresh_dir("render_step_a"), b = fresh_dir("render_step_b");
    const std::string range =
        " --from " + std::to_string(m) + " --to " + std::to_string(m + 10) + " --step 5";
    REQUIRE(run_knot("render --out '" + a + "'" + range + " --jobs 1", "render_step_a").status ==
            0);
    REQUIRE(run_knot("render --out '" + b + "'" + range + " --jobs 3", "render_step_b").status ==
            0);
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(a))
        names.insert(e.path().filename().string());
    char n0[32], n1[32], n2[32];
    std::snprintf(n0, sizeof n0, "frame_%05d.png", m);
    std::snprintf(n1, sizeof n1, "frame_%05d.png", m + 5);
    std::snprintf(n2, sizeof n2, "frame_%05d.png", m + 10);
    CHECK(names == std::set<std::string>{n0, n1, n2});
    for (int f : {m, m + 5, m + 10})
        CHECK(read_file(frame_path(a, f)) == read_file(frame_path(b, f)));
}

TEST_CASE("render: frame 0 is the same in linear and spline mode, a frame between keys is not") {
    CHECK(render_one(0, "--interp linear", "render_lin0") ==
          render_one(0, "--interp spline", "render_spl0"));
    const int m = mid_frame();
    CHECK(render_one(m, "--interp linear", "render_linm") !=
          render_one(m, "--interp spline", "render_splm"));
    CHECK(render_one(m, "", "render_defm") == render_one(m, "--interp spline", "render_splm"));
}

TEST_CASE(
    "render --compare: the linear and the spline frame side by side at full size, under labels") {
    const int m = mid_frame();
    const std::string dm = fresh_dir("render_cmpm");
    REQUIRE(run_knot("render --compare --out '" + dm + "' --from " + std::to_string(m) + " --to " +
                         std::to_string(m),
                     "render_cmpm")
                .status == 0);
    CHECK(png_size(read_file(frame_path(dm, m))) == Size{640, 212});
    const Image cmp = load_png(frame_path(dm, m));
    const std::string dl = fresh_dir("render_cmp_lin"), ds = fresh_dir("render_cmp_spl");
    const std::string one = " --from " + std::to_string(m) + " --to " + std::to_string(m);
    REQUIRE(run_knot("render --interp linear --out '" + dl + "'" + one, "render_cmp_lin").status ==
            0);
    REQUIRE(run_knot("render --interp spline --out '" + ds + "'" + one, "render_cmp_spl").status ==
            0);
    const Image lin = load_png(frame_path(dl, m)), spl = load_png(frame_path(ds, m));
    // Under the 12 label rows, the left half is the linear frame rendered
    // alone and the right half the spline frame, pixel for pixel.
    int left_wrong = 0, right_wrong = 0, halves_differ = 0, label = 0;
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 320; ++x) {
            left_wrong += cmp.at(x, 12 + y) != lin.at(x, y);
            right_wrong += cmp.at(320 + x, 12 + y) != spl.at(x, y);
            halves_differ += lin.at(x, y) != spl.at(x, y);
        }
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 640; ++x)
            label += cmp.at(x, y) != 0;
    CHECK(left_wrong == 0);
    CHECK(right_wrong == 0);
    CHECK(halves_differ > 500); // a frame between keys
    CHECK(label > 80);          // "linear" and "spline"

    // The video of --compare is the same 640x212 picture.
    const auto v = run_knot("render --compare --y4m - --y4m-chroma 444" + one, "render_cmp_y4m");
    REQUIRE(v.status == 0);
    const std::string header = "YUV4MPEG2 W640 H212 F50:1 Ip A1:1 C444\n";
    CHECK(v.out.compare(0, header.size(), header) == 0);
    CHECK(v.out.size() == header.size() + 6 + 3 * 640 * 212);
}

TEST_CASE("render --trail: one PNG, linear and spline side by side, the newest frame over fainter "
          "ghosts") {
    const std::string dir = fresh_dir("render_trail");
    const auto r = run_knot("render --trail --from 780 --to 920 --every 35 --out '" + dir + "'",
                            "render_trail");
    REQUIRE(r.status == 0);
    CHECK(r.out == "knot render: trail of 5 frames (780..920 every 35), linear | spline, in " +
                       dir + "/trail_00780_00920.png\n");
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file();
    CHECK(files == 1);
    const Image trail = load_png(dir + "/trail_00780_00920.png");
    REQUIRE(trail.w == 640);
    REQUIRE(trail.h == 212);
    // The newest frame, rendered alone: where the trail differs from it, the
    // trail is brighter in some channel (a ghost), never darker.
    for (const char* mode : {"linear", "spline"}) {
        CAPTURE(mode);
        const std::string d = fresh_dir(std::string("render_trail_") + mode);
        REQUIRE(run_knot("render --from 920 --to 920 --interp " + std::string(mode) + " --out '" +
                             d + "'",
                         "render_trail_one")
                    .status == 0);
        const Image newest = load_png(frame_path(d, 920));
        const int x0 = std::string(mode) == "linear" ? 0 : 320;
        int same = 0, darker = 0;
        for (int y = 0; y < 200; ++y)
            for (int x = 0; x < 320; ++x) {
                const std::uint32_t t = trail.at(x0 + x, 12 + y), n = newest.at(x, y);
                same += t == n;
                for (int shift : {16, 8, 0})
                    darker += ((t >> shift) & 255u) < ((n >> shift) & 255u);
            }
        CHECK(darker == 0);
        CHECK(same > 320 * 200 / 2);
        CHECK(same < 320 * 200); // the ghosts show
    }
}

TEST_CASE("render --falcon: a different, still 320x200 picture") {
    const int m = mid_frame();
    const std::string falcon = render_one(m, "--falcon", "render_falcon");
    CHECK(png_size(falcon) == Size{320, 200});
    CHECK(falcon != render_one(m, "", "render_nofalcon"));
}

TEST_CASE("render --tracks: the dumped tracks give identical frames; one edited key changes later "
          "frames only") {
    const std::string dir = fresh_dir("render_tracks");
    const std::string dumped = dir + "/dumped.tracks";
    REQUIRE(run_knot("tracks dump --out '" + dumped + "'", "render_tracks_dump").status == 0);
    CHECK(read_file(dumped) == std::string(knot::default_tracks_text()));
    const int m = mid_frame();
    for (int f : {0, m})
        CHECK(render_one(f, "--tracks '" + dumped + "'", "render_tracks_file") ==
              render_one(f, "", "render_tracks_builtin"));

    // Move the third key of the torus camera's zoom.
    std::vector<std::string> lines = split_lines(read_file(dumped));
    const int header = find_line(lines, "track torus.camera.zoom ");
    REQUIRE(header >= 0);
    int key_line = -1, seen = 0;
    for (std::size_t i = static_cast<std::size_t>(header) + 1; i < lines.size() && key_line < 0;
         ++i) {
        const auto w = words(lines[i]);
        if (!w.empty() && w[0][0] >= '0' && w[0][0] <= '9' && ++seen == 3)
            key_line = static_cast<int>(i);
    }
    REQUIRE(key_line > 0);
    std::vector<std::string> w = words(lines[static_cast<std::size_t>(key_line)]);
    const int key_frame = std::stoi(w[0]);
    const double old_value = std::stod(w[1]);
    w[1] = old_value > 3 ? "2.25" : "3.75";
    std::string edited_line = " ";
    for (const auto& x : w)
        edited_line += " " + x;
    lines[static_cast<std::size_t>(key_line)] = edited_line;
    const std::string edited = dir + "/edited.tracks";
    write_text(edited, join_lines(lines));
    REQUIRE(run_knot("tracks check '" + edited + "'", "render_tracks_check").status == 0);
    CHECK(render_one(0, "--tracks '" + edited + "'", "render_edit0") ==
          render_one(0, "", "render_orig0"));
    CHECK(render_one(key_frame, "--tracks '" + edited + "'", "render_editk") !=
          render_one(key_frame, "", "render_origk"));
}

TEST_CASE("render --y4m: header, frame layout and the PNG's own colours") {
    const int m = mid_frame();
    const std::string dir = fresh_dir("render_y4m");
    const std::string range = " --from " + std::to_string(m) + " --to " + std::to_string(m + 2);
    const auto r =
        run_knot("render --out '" + dir + "' --y4m '" + dir + "/demo.y4m' --y4m-chroma 444" + range,
                 "render_y4m");
    REQUIRE(r.status == 0);
    const std::string video = read_file(dir + "/demo.y4m");
    const std::string header = "YUV4MPEG2 W320 H200 F50:1 Ip A1:1 C444\n";
    CHECK(video.compare(0, header.size(), header) == 0);
    CHECK(video.size() == header.size() + 3 * (6 + 320 * 200 * 3));
    CHECK(video.compare(header.size(), 6, "FRAME\n") == 0);
    // The first frame's Y plane is the BT.601 luma of the PNG frame.
    const Image img = load_png(frame_path(dir, m));
    std::size_t mismatches = 0;
    for (int i = 0; i < 320 * 200; ++i) {
        const std::uint32_t p = img.px[static_cast<std::size_t>(i)];
        const auto yuv = knot::cli::rgb_to_yuv601(
            static_cast<int>(p >> 16), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255));
        mismatches += static_cast<unsigned char>(
                          video[header.size() + 6 + static_cast<std::size_t>(i)]) != yuv.y;
    }
    CHECK(mismatches == 0);
    // No temporary file is left beside it.
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        files += e.is_regular_file();
    CHECK(files == 4);

    const auto s = run_knot("render --y4m - --y4m-chroma 420jpeg" + range, "render_y4m_stdout");
    REQUIRE(s.status == 0);
    const std::string h420 = "YUV4MPEG2 W320 H200 F50:1 Ip A1:1 C420jpeg\n";
    CHECK(s.out.compare(0, h420.size(), h420) == 0);
    CHECK(s.out.size() == h420.size() + 3 * (6 + 320 * 200 + 2 * 160 * 100));
    CHECK(s.err == "");
}

TEST_CASE("render: bad arguments exit 2 with one line") {
    const std::string last = std::to_string(knot::demo_frame_count() - 1);
    const std::string past = std::to_string(knot::demo_frame_count());
    const std::string dir = fresh_dir("render_bad");
    struct Case {
        std::string args, err;
    };
    const Case cases[] = {
        {"--from 10 --to 5",
         "knot: bad range: --from 10 is after --to 5 (see knot render --help)\n"},
        {"--to " + past, "knot: bad --to '" + past + "': expected a whole number 0.." + last +
                             " (see knot render --help)\n"},
        {"--from -1", "knot: bad --from '-1': expected a whole number 0.." + last +
                          " (see knot render --help)\n"},
        {"--from x", "knot: bad --from 'x': expected a whole number 0.." + last +
                         " (see knot render --help)\n"},
        {"--step 0", "knot: bad --step '0': expected a whole number 1.." +
                         std::to_string(knot::demo_frame_count()) + " (see knot render --help)\n"},
        {"--jobs 0",
         "knot: bad --jobs '0': expected a whole number 1..256 (see knot render --help)\n"},
        {"--jobs 257",
         "knot: bad --jobs '257': expected a whole number 1..256 (see knot render --help)\n"},
        {"--interp cubic", ""},
        {"--y4m-chroma 422", ""},
        {"--bogus", "knot: unknown option '--bogus' (see knot render --help)\n"},
        // CLI11's own words ("The following arguments were not expected: 0
        // --form", "--out: 1 required TEXT missing") in knot's.
        {"--form 0", "knot: unknown option '--form' (see knot render --help)\n"},
        {"--to 3 --form 0 x", "knot: unknown option '--form' (see knot render --help)\n"},
        {"extra", "knot: unexpected argument 'extra' (see knot render --help)\n"},
        {"-- x y", "knot: unexpected argument 'x' (see knot render --help)\n"},
        // "--out=" is an empty value, not a request to take the next word.
        {"--y4m= --to 0", "knot: empty value for --y4m (see knot render --help)\n"},
        {"--out", "knot: --out needs a value (see knot render --help)\n"},
        {"--from 1 --from 2", "knot: --from given more than once (see knot render --help)\n"},
        // A flag takes no value (`bench --quick=0` ran the whole bench).
        {"--falcon=0", "knot: --falcon takes no value (see knot render --help)\n"},
        // WAV or YUV4MPEG2 data under another format's name is a mistake (as plot's PNG).
        {"--y4m '" + dir + "/never.mp4'", "knot: --y4m " + dir +
                                              "/never.mp4: --y4m writes YUV4MPEG2 only (name the "
                                              "file .y4m) (see knot render --help)\n"},
        {"--wav '" + dir + "/never.mp3'", "knot: --wav " + dir +
                                              "/never.mp3: --wav writes WAV only (name the file "
                                              ".wav) (see knot render --help)\n"},
        // --y4m-chroma changes only the --y4m stream: alone (or with --video) it did nothing.
        {"--y4m-chroma 444", "knot: --y4m-chroma requires --y4m (see knot render --help)\n"},
        {"--y4m-chroma 444 --video '" + dir + "/never.mp4'",
         "knot: --y4m-chroma requires --y4m (see knot render --help)\n"},
        // --trail makes one still: no video, no sound, no second way to show both paths.
        {"--trail --from 780 --to 920 --y4m '" + dir + "/never.y4m'",
         "knot: --trail excludes --y4m (see knot render --help)\n"},
        {"--trail --from 780 --to 920 --wav '" + dir + "/never.wav'",
         "knot: --trail excludes --wav (see knot render --help)\n"},
        {"--trail --from 780 --to 920 --video '" + dir + "/never.mp4'",
         "knot: --trail excludes --video (see knot render --help)\n"},
        {"--trail --from 780 --to 920 --compare", ""},
        {"--trail --from 780 --to 920 --interp linear", ""},
        {"--trail --from 780 --to 920 --step 2", ""},
        {"--every 5 --from 780 --to 920",
         "knot: --every requires --trail (see knot render --help)\n"},
        {"--trail --from 920 --to 780",
         "knot: bad range: --from 920 is after --to 780 (see knot render --help)\n"},
        {"--trail --from 0 --to 1000 --every 10",
         "knot: --trail: 0..1000 every 10 is 101 frames; at most 64 overlay well (a shorter range "
         "or a larger "
         "--every) (see knot render --help)\n"},
        {"--trail", ""}, // the whole demo at every 10th frame
        {"--trail --from 780 --to 920 --every 0", ""},
        {"--trail --from 780 --to 920 --every ''", ""},
    };
    for (const auto& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot("render --out '" + dir + "/never' " + c.args, "render_bad");
        CHECK(r.status == 2);
        CHECK(line_count(r.err) == 1);
        CHECK(r.err.rfind("knot: ", 0) == 0);
        if (!c.err.empty()) CHECK(r.err == c.err);
        CHECK(r.out == "");
        CHECK(!exists(dir + "/never"));
        CHECK(!exists(dir + "/never.y4m"));
        CHECK(!exists(dir + "/never.wav"));
    }
}

TEST_CASE("render: an output that cannot be written exits 1 with one line") {
    const std::string dir = fresh_dir("render_unwritable");
    write_text(dir + "/plain", "a regular file\n");
    struct Case {
        std::string args, err;
    };
    const Case cases[] = {
        {"--out /proc/knot", "knot: cannot write /proc/knot: "},
        // A file where the folder goes, or above it: named, not "Not a directory".
        {"--out '" + dir + "/plain/sub'",
         "knot: cannot write " + dir + "/plain/sub: " + dir + "/plain is a file, not a folder\n"},
        {"--out '" + dir + "/plain'",
         "knot: cannot write " + dir + "/plain: it is a file, not a folder\n"},
        {"--y4m /proc/knot.y4m", "knot: cannot write /proc/knot.y4m: "},
    };
    for (const auto& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot("render --from 0 --to 0 " + c.args, "render_unwritable");
        CHECK(r.status == 1);
        CHECK(line_count(r.err) == 1);
        CHECK(r.err.rfind(c.err, 0) == 0);
    }
    CHECK(read_file(dir + "/plain") == "a regular file\n");
    // "link/../plain" is the link target's parent's "plain", a folder knot
    // may make: the file system decides, not the name on paper.
    std::filesystem::create_directories(dir + "/other/deep");
    std::filesystem::create_directory_symlink("other/deep", dir + "/link");
    const auto r =
        run_knot("render --from 0 --to 0 --out '" + dir + "/link/../plain'", "render_link_parent");
    CHECK(r.status == 0);
    CHECK(exists(dir + "/other/plain/frame_00000.png"));
    CHECK(read_file(dir + "/plain") == "a regular file\n");
}

TEST_CASE(
    "render: the video defaults to 4:2:0, one frame is named as one, --compare refuses --interp") {
    const std::string dir = fresh_dir("render_defaults");
    const auto r = run_knot("render --from 5 --to 5 --out '" + dir + "' --y4m '" + dir + "/v.y4m'",
                            "render_defaults");
    REQUIRE(r.status == 0);
    const std::string header = "YUV4MPEG2 W320 H200 F50:1 Ip A1:1 C420jpeg\n";
    const std::string video = read_file(dir + "/v.y4m");
    CHECK(video.compare(0, header.size(), header) == 0);
    CHECK(video.size() == header.size() + 6 + 320 * 200 + 2 * 160 * 100);
    CHECK(r.out == "knot render: 1 frame, " + dir +
                       "/frame_00005.png\nknot render: 1 frame of video in " + dir + "/v.y4m\n");
    const auto both = run_knot(
        "render --compare --interp linear --from 5 --to 5 --out '" + dir + "'", "render_conflict");
    CHECK(both.status == 2);
    CHECK(both.err == "knot: --interp excludes --compare (see knot render --help)\n");
    const auto help = run_knot("render --help", "render_help");
    // Numeric options say what they take, not TEXT.
    for (const char* opt : {"--from FRAME", "--to FRAME", "--step N", "--jobs N"}) {
        CAPTURE(opt);
        CHECK(help.out.find(opt) != std::string::npos);
    }
}
