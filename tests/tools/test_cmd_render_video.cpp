// `knot render --video`: a short export checked with ffprobe (streams, size,
// 50 fps, duration) and against knot's own PNG of the same frame; and its
// failures: no ffmpeg, an ffmpeg that fails (a fake one, so these run
// without ffmpeg too), an unwritable output, an export stopped by SIGINT.
// Each leaves no FILE.mp4 and no temporary behind.
#include "tests/support/files.hpp"
#include "tests/tools/image.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/video_export.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace knot::test;
namespace fs = std::filesystem;

namespace {

bool on_path(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

std::vector<std::string> names_in(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        out.push_back(e.path().filename().string());
    return out;
}

// An executable shell script standing in for ffmpeg (shell built-ins only, as
// its PATH holds nothing else): `body` runs after it has written "ran" to
// dir/ran.
std::string fake_ffmpeg(const std::string& dir, const std::string& body) {
    fs::create_directories(dir);
    write_text(dir + "/ffmpeg", "#!/bin/sh\necho ran >'" + dir + "/ran'\n" + body);
    ::chmod((dir + "/ffmpeg").c_str(), 0755);
    return dir;
}

// ffprobe's compact output, one map of key=value per stream.
std::vector<std::map<std::string, std::string>> probe_streams(const std::string& file,
                                                              const std::string& tag) {
    const std::string out = knot::test::output_dir() + "/" + tag + ".probe";
    const std::string cmd =
        "ffprobe -v error -show_entries "
        "stream=codec_type,codec_name,pix_fmt,width,height,r_frame_rate,nb_frames,duration,"
        "sample_rate,channels -of compact=p=0 '" +
        file + "' >'" + out + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::vector<std::map<std::string, std::string>> streams;
    for (const std::string& line : split_lines(read_file(out))) {
        std::map<std::string, std::string> s;
        std::size_t at = 0;
        while (at <= line.size()) {
            std::size_t bar = line.find('|', at);
            if (bar == std::string::npos) bar = line.size();
            const std::string kv = line.substr(at, bar - at);
            const std::size_t eq = kv.find('=');
            if (eq != std::string::npos) s[kv.substr(0, eq)] = kv.substr(eq + 1);
            at = bar + 1;
        }
        streams.push_back(s);
    }
    return streams;
}

} // namespace

TEST_CASE(
    "render --video: H.264 yuv420p 960x600 at 50 fps with AAC sound, the frames knot renders") {
    if (!on_path("ffmpeg") || !on_path("ffprobe")) {
        MESSAGE("ffmpeg/ffprobe not on PATH: the --video export test is skipped (Debian package "
                "ffmpeg)");
        return;
    }
    const std::string dir = fresh_dir("render_video");
    const auto r =
        run_knot("render --video '" + dir + "/v.mp4' --from 1000 --to 1099", "render_video");
    REQUIRE(r.status == 0);
    CHECK(r.out == "knot render: 100 frames of video with sound (960x600 H.264, AAC) in " + dir +
                       "/v.mp4\n");
    CHECK(r.err == ""); // nothing of ffmpeg's on the terminal
    CHECK(names_in(dir) == std::vector<std::string>{"v.mp4"}); // no frames, no temporary

    const auto streams = probe_streams(dir + "/v.mp4", "render_video");
    REQUIRE(streams.size() == 2);
    const auto& v = streams[0].at("codec_type") == "video" ? streams[0] : streams[1];
    const auto& a = streams[0].at("codec_type") == "video" ? streams[1] : streams[0];
    CHECK(v.at("codec_type") == "video");
    CHECK(v.at("codec_name") == "h264");
    CHECK(v.at("pix_fmt") == "yuv420p");
    CHECK(std::stoi(v.at("width")) >= 960);
    CHECK(std::stoi(v.at("height")) >= 600);
    CHECK(v.at("r_frame_rate") == "50/1");
    CHECK(v.at("nb_frames") == "100");
    CHECK(std::stod(v.at("duration")) == doctest::Approx(2.0).epsilon(0.0001));
    CHECK(a.at("codec_type") == "audio");
    CHECK(a.at("codec_name") == "aac");
    CHECK(a.at("sample_rate") == "48000");
    CHECK(a.at("channels") == "2");
    // AAC pads to whole 1024-sample blocks: within two video frames.
    CHECK(std::stod(a.at("duration")) == doctest::Approx(2.0).epsilon(0.02));

    // Frame 50 of the video, decoded by ffmpeg, is knot's frame 1050 with each
    // pixel a 3x3 block: close to knot's lossless PNG of that frame (H.264 is
    // lossy), and closer to it than to the frames before and after.
    REQUIRE(std::system(("ffmpeg -nostdin -v error -y -i '" + dir +
                         "/v.mp4' -vf 'select=eq(n\\,50)' -frames:v 1 '" + dir +
                         "/../render_video_50.png'")
                            .c_str()) == 0);
    const std::string pngs = dir + "/../render_video_png";
    REQUIRE(run_knot("render --from 1049 --to 1051 --out '" + pngs + "'", "render_video").status ==
            0);
    const Image got = load_png(dir + "/../render_video_50.png");
    REQUIRE(got.w == 960);
    REQUIRE(got.h == 600);
    auto mean_difference = [&](const std::string& png) {
        const Image want = load_png(pngs + "/" + png);
        long long sum = 0;
        for (int y = 0; y < 600; ++y)
            for (int x = 0; x < 960; ++x) {
                const std::uint32_t g = got.at(x, y), w = want.at(x / 3, y / 3);
                for (const int shift : {0, 8, 16})
                    sum += std::llabs(static_cast<long long>((g >> shift) & 255) -
                                      static_cast<long long>((w >> shift) & 255));
            }
        return static_cast<double>(sum) / (960.0 * 600.0 * 3.0);
    };
    const double before = mean_difference("frame_01049.png");
    const double same = mean_difference("frame_01050.png");
    const double after = mean_difference("frame_01051.png");
    CAPTURE(before);
    CAPTURE(same);
    CAPTURE(after);
    CHECK(same < 3.0); // levels of 255, on average over every channel
    CHECK(same < before);
    CHECK(same < after);
}

TEST_CASE("render --video -: the finished MP4 on stdout, and nothing else there") {
    if (!on_path("ffmpeg") || !on_path("ffprobe")) {
        MESSAGE(
            "ffmpeg/ffprobe not on PATH: the --video - test is skipped (Debian package ffmpeg)");
        return;
    }
    const auto r = run_knot("render --video - --from 0 --to 9", "render_video_stdout");
    REQUIRE(r.status == 0);
    CHECK(r.out.substr(4, 4) == "ftyp"); // an MP4 from its first byte
    const auto streams =
        probe_streams(knot::test::output_dir() + "/render_video_stdout.out", "render_video_stdout");
    REQUIRE(streams.size() == 2);
    CHECK(streams[0].at("nb_frames") == "10");
}

TEST_CASE("render --video: no ffmpeg, an ffmpeg failing midway, an ffmpeg that cannot start: "
          "one line each, exit 1, nothing written") {
    struct BrokenFfmpeg {
        std::string tag;
        std::string script; // the whole text of the fake ffmpeg; empty: none on PATH
        int to;             // the last frame rendered
        std::string err; // knot's one line; BIN stands for the fake's folder, DIR for the output's
    };
    const std::vector<BrokenFfmpeg> cases = {
        {"render_video_noffmpeg", "", 9,
         "knot: ffmpeg not found on PATH: install the Debian package ffmpeg\n"},
        // Exits before reading a byte: its status is all there is to tell.
        {"render_video_exit1", "#!/bin/sh\nexit 1\n", 99, "knot: ffmpeg failed: exit status 1\n"},
        // 100 KB of stderr with no line break: one line of its first 200 bytes.
        {"render_video_flood",
         "#!/bin/sh\nx=" + std::string(50, 'x') +
             "\ni=0\nwhile [ $i -lt 2000 ]; do printf $x >&2; i=$((i+1)); done\nexit 1\n",
         99, "knot: ffmpeg failed: " + std::string(200, 'x') + "...\n"},
        // Reads the y4m header, then dies while knot still writes frames (a broken pipe).
        {"render_video_fails",
         "#!/bin/sh\nread -r header\necho 'first line' >&2\necho 'fake: it broke' >&2\nexit 3\n",
         99, "knot: ffmpeg failed: fake: it broke\n"},
        // ffmpeg's message names the file it writes, knot's temporary: the
        // line names the file the user asked for.
        {"render_video_names_temp",
         "#!/bin/sh\nread -r header\nfor a; do last=$a; done\necho \"Error opening output file "
         "$last.\" >&2\nexit 1\n",
         9, "knot: ffmpeg failed: Error opening output file DIR/v.mp4.\n"},
        // Exits 0 at once, or after part of the stream, or takes it all and
        // writes nothing: "success" that made no video is a failure.
        {"render_video_exit0", "#!/bin/sh\nexit 0\n", 99,
         "knot: ffmpeg failed: it exited before it took every frame (exit status 0)\n"},
        {"render_video_part0", "#!/bin/sh\n/usr/bin/head -c 100 >/dev/null\nexit 0\n", 99,
         "knot: ffmpeg failed: it exited before it took every frame (exit status 0)\n"},
        {"render_video_nothing", "#!/bin/sh\n/usr/bin/cat >/dev/null\nexit 0\n", 9,
         "knot: ffmpeg failed: it wrote no video (exit status 0)\n"},
        // ffmpeg's lines that only say it failed come after the one with the cause.
        {"render_video_trailer",
         "#!/bin/sh\nread -r header\necho 'Could not write header for output file #0: No space "
         "left on device' >&2\necho 'Error initializing output stream 0:1 --' >&2\necho "
         "'Conversion failed!' >&2\nexit 1\n",
         9,
         "knot: ffmpeg failed: Could not write header for output file #0: No space left on "
         "device\n"},
        // exec fails: ENOENT
        {"render_video_noexec", "#!/no/such/interpreter\n", 9,
         "knot: cannot run BIN/ffmpeg: No such file or directory\n"},
    };
    for (const BrokenFfmpeg& c : cases) {
        CAPTURE(c.tag);
        const std::string dir = fresh_dir(c.tag);
        const std::string bin = dir + "/../" + c.tag + "_bin";
        fs::remove_all(bin);
        fs::create_directories(bin);
        if (!c.script.empty()) {
            write_text(bin + "/ffmpeg", c.script);
            ::chmod((bin + "/ffmpeg").c_str(), 0755);
        }
        const auto r = run_knot_env(
            "env PATH='" + bin + "'",
            "render --video '" + dir + "/v.mp4' --from 0 --to " + std::to_string(c.to), c.tag);
        std::string err = c.err;
        if (const std::size_t at = err.find("BIN"); at != std::string::npos)
            err.replace(at, 3, bin);
        if (const std::size_t at = err.find("DIR"); at != std::string::npos)
            err.replace(at, 3, dir);
        CHECK(r.status == 1);
        CHECK(r.err == err);
        CHECK(r.out == "");
        CHECK(fs::is_empty(dir));
    }
}

TEST_CASE("render --video: an ffmpeg that exits leaving a program of its own on the pipes: the "
          "failure at once, that program killed, nothing written") {
    const std::string dir = fresh_dir("render_video_leftover");
    const std::string bin = dir + "/../render_video_leftover_bin";
    fs::remove_all(bin);
    // Before, knot read ffmpeg's stdout and stderr (the background program
    // holds them) until that program exited, after writing `late`; an endless
    // one hung knot for good.
    // (A program that wrote a file a second later failed under load: a
    // sanitizer build could take that second to see ffmpeg exit.)
    fake_ffmpeg(bin, lingering_program(bin + "/pid") + "\nexit 1\n");
    const auto started = std::chrono::steady_clock::now();
    const auto r = run_knot_env("env PATH='" + bin + "'",
                                "render --video '" + dir + "/v.mp4' --from 0 --to 99",
                                "render_video_leftover");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: ffmpeg failed: exit status 1\n");
    CHECK(r.out == "");
    CHECK(fs::is_empty(dir));
    // Not after the program's 30 s: knot did not wait for the pipes to close.
    CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(25));
    CHECK(lingering_program_gone(bin + "/pid"));
}

TEST_CASE("render --video to a device whose temporary cannot be made: the error names the "
          "output") {
    // ffmpeg writes a file of knot's own in $TMPDIR, copied to the device at
    // the end; that file's name (knot-video-XXXXXX) used to be the error's.
    const std::string dir = fresh_dir("render_video_tmpdir");
    const std::string bin = fake_ffmpeg(dir + "/bin", "exit 0\n");
    fs::remove(bin + "/ran");
    // --video - is stdout, by that name.
    for (const std::pair<const char*, const char*>& c :
         {std::pair{"/dev/null", "/dev/null"}, std::pair{"-", "stdout"}}) {
        const char* video = c.first; // not a structured binding: clang 14 cannot CAPTURE one
        const char* shown = c.second;
        CAPTURE(video);
        const auto r = run_knot_env("env TMPDIR=/proc/self PATH='" + bin + "'",
                                    std::string("render --video ") + video + " --from 0 --to 9",
                                    "render_video_tmpdir");
        CHECK(r.status == 1);
        CHECK(r.err == std::string("knot: cannot write ") + shown +
                           ": cannot create a temporary file in /proc/self (No such file or "
                           "directory)\n");
        CHECK_FALSE(exists(bin + "/ran"));
    }
}

TEST_CASE(
    "render --video: an output that cannot be written fails before ffmpeg runs, nothing written") {
    const std::string dir = fresh_dir("render_video_bad");
    const std::string bin = fake_ffmpeg(dir + "/../render_video_bad_bin", "exit 0\n");
    fs::remove(bin + "/ran");
    std::vector<std::pair<std::string, std::string>> cases = {
        {dir, "knot: cannot write " + dir + ": Is a directory\n"},
        {dir + "/no/such/v.mp4",
         "knot: cannot write " + dir + "/no/such/v.mp4: No such file or directory\n"},
        // A folder that refuses new files: said so, not "No such file or directory".
        {"/proc/self/mem", "knot: cannot write /proc/self/mem: cannot create a temporary file "
                           "beside it (No such file or directory)\n"}};
    if (::geteuid() != 0) { // root writes into a read-only folder anyway
        fs::create_directories(dir + "/ro");
        ::chmod((dir + "/ro").c_str(), 0555);
        cases.emplace_back(dir + "/ro/v.mp4",
                           "knot: cannot write " + dir + "/ro/v.mp4: Permission denied\n");
    }
    for (const auto& c : cases) { // no structured binding: clang 14 cannot capture one
        CAPTURE(c.first);
        const auto r =
            run_knot_env("env PATH='" + bin + "'",
                         "render --video '" + c.first + "' --from 0 --to 9", "render_video_bad");
        CHECK(r.status == 1);
        CHECK(r.err == c.second);
        CHECK(r.out == "");
    }
    CHECK_FALSE(exists(bin + "/ran"));
    if (exists(dir + "/ro")) {
        CHECK(fs::is_empty(dir + "/ro"));
        ::chmod((dir + "/ro").c_str(), 0755);
    }
}

TEST_CASE("render --video: --step and a second stdout output are usage errors") {
    const std::string dir = fresh_dir("render_video_usage");
    const auto step = run_knot("render --video '" + dir + "/v.mp4' --step 2", "render_video_usage");
    CHECK(step.status == 2);
    CHECK(step.err == "knot: --video takes every frame: it cannot be used with --step (see knot "
                      "render --help)\n");
    const auto both = run_knot("render --video - --y4m - --from 0 --to 1", "render_video_usage");
    CHECK(both.status == 2);
    CHECK(both.err ==
          "knot: --video - and --y4m - cannot both write to stdout (see knot render --help)\n");
    CHECK(fs::is_empty(dir));
}

TEST_CASE(
    "render --video stopped by SIGINT halfway: ffmpeg is stopped, no FILE.mp4, no temporary") {
    if (!on_path("ffmpeg")) {
        MESSAGE("ffmpeg not on PATH: the interrupted --video export test is skipped (Debian "
                "package ffmpeg)");
        return;
    }
    const std::string dir = fresh_dir("render_video_sigint");
    const std::string status = dir + "/../render_video_sigint.status";
    // The whole demo; SIGINT as soon as ffmpeg has written 100 KB of its
    // temporary, thousands of frames before the end. `env --default-signal`
    // undoes the shell's ignoring SIGINT for a background command.
    const std::string cmd = "sh -c 'env --default-signal=INT \"" + std::string(KNOT_BINARY) +
                            "\" render --video \"" + dir + "/v.mp4\" --to 1999 >/dev/null 2>\"" +
                            dir +
                            ".err\" & p=$!; i=0; "
                            "while [ -z \"$(find \"" +
                            dir +
                            "\" -name \".knot-*.tmp\" -size +100k)\" ] && [ $i -lt 3000 ]; do "
                            "sleep 0.01; i=$((i+1)); done; kill -INT $p; wait $p; echo $? >\"" +
                            status + "\"'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    CHECK(read_file(status) == "130\n");
    CHECK(read_file(dir + ".err") ==
          "knot render: interrupted (signal 2); the frames written are whole\n");
    CHECK(fs::is_empty(dir));
    // No ffmpeg left running on the temporary (its command line names the folder).
    int left = 0;
    for (const auto& p : fs::directory_iterator("/proc")) {
        std::string cmdline;
        try {
            cmdline = read_file(p.path().string() + "/cmdline");
        } catch (const std::exception&) {
            continue;
        }
        left += cmdline.find(dir + "/.knot-") != std::string::npos;
    }
    CHECK(left == 0);
}

TEST_CASE("render --video: the file name chooses the container; an unknown extension is a usage "
          "error before anything is written") {
    CHECK(knot::cli::video_container("demo.mp4") == "mp4");
    CHECK(knot::cli::video_container("/tmp/a.b/DEMO.M4V") == "mp4");
    CHECK(knot::cli::video_container("-") == "mp4");
    CHECK(knot::cli::video_container("/dev/stdout") == "mp4");
    CHECK(knot::cli::video_container("clip.MOV") == "mov");
    CHECK(knot::cli::video_container("clip.mkv") == "matroska");
    CHECK(knot::cli::video_container("clip.txt") == "");
    CHECK(knot::cli::video_container("clip.mp4.avi") == "");

    const std::string dir = fresh_dir("render_video_container");
    const auto bad = run_knot("render --video '" + dir + "/v.txt' --from 0 --to 4",
                              "render_video_container_bad");
    CHECK(bad.status == 2);
    CHECK(bad.err == "knot: --video '" + dir +
                         "/v.txt': name the file .mp4, .m4v, .mov or .mkv (the name chooses the "
                         "container) (see knot render --help)\n");
    CHECK(fs::is_empty(dir));

    if (!on_path("ffmpeg") || !on_path("ffprobe")) {
        MESSAGE("ffmpeg/ffprobe not on PATH: the .mkv export is not checked (Debian package "
                "ffmpeg)");
        return;
    }
    const auto mkv = run_knot("render --video '" + dir + "/v.mkv' --from 0 --to 4",
                              "render_video_container_mkv");
    REQUIRE(mkv.status == 0);
    const std::string format = knot::test::output_dir() + "/render_video_container.format";
    REQUIRE(std::system(("ffprobe -v error -show_entries format=format_name -of csv=p=0 '" + dir +
                         "/v.mkv' >'" + format + "'")
                            .c_str()) == 0);
    CHECK(read_file(format) == "\"matroska,webm\"\n"); // csv quotes a value with a comma
    const auto streams = probe_streams(dir + "/v.mkv", "render_video_container_mkv");
    REQUIRE(streams.size() == 2);
    CHECK(streams[0].at("codec_name") == "h264");
    CHECK(streams[0].at("width") == "960");
    CHECK(streams[1].at("codec_name") == "aac");
}

TEST_CASE("render --compare --video: the side-by-side picture, 3x, 1920x636") {
    if (!on_path("ffmpeg") || !on_path("ffprobe")) {
        MESSAGE("ffmpeg/ffprobe not on PATH: the --compare --video test is skipped (Debian "
                "package ffmpeg)");
        return;
    }
    const std::string dir = fresh_dir("render_video_compare");
    const auto r = run_knot("render --compare --video '" + dir + "/v.mp4' --from 100 --to 102",
                            "render_video_compare");
    REQUIRE(r.status == 0);
    const auto streams = probe_streams(dir + "/v.mp4", "render_video_compare");
    REQUIRE(streams.size() == 2);
    CHECK(streams[0].at("width") == "1920"); // 2 x 320 pixels, 3x
    CHECK(streams[0].at("height") == "636"); // 200 pixels and the 12-pixel label band, 3x
    CHECK(streams[0].at("nb_frames") == "3");
}
