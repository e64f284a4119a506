// Where knot's outputs go: devices stay devices, write errors fail the command
// (stdout's too), a closed pipe is reported, a signal stops a write blocked on
// a reader that stopped reading, and a signal ignored at start stays ignored.
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace knot::test;
namespace fs = std::filesystem;

namespace {

const std::string kKnot = std::string("'") + KNOT_BINARY + "'";

int temporaries_in(const std::string& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        n += e.path().filename().string().find(".tmp") != std::string::npos;
    return n;
}

} // namespace

TEST_CASE("a write error on stdout fails the command") {
    const std::string dir = fresh_dir("stdout_full");
    write_text(dir + "/ok.tracks", dumped_tracks());
    for (const std::string& args :
         {std::string("spline hermite 0,0 50,100 10,20 15,25"), std::string("--version"),
          std::string("tracks dump"), std::string("tracks sample fade --to 3"),
          "tracks check '" + dir + "/ok.tracks'",
          "plot fade --from 0 --to 5 --out '" + dir + "/p.png'",
          "render --from 0 --to 0 --out '" + dir + "/f'"}) {
        CAPTURE(args);
        REQUIRE(run_bash(kKnot + " " + args + " >/dev/full 2>'" + dir + "/err'; echo $? >'" + dir +
                         "/status'") == 0);
        CHECK(read_file(dir + "/status") == "1\n");
        CHECK(read_file(dir + "/err") ==
              "knot: cannot write stdout: write failed: No space left on device\n");
    }
}

TEST_CASE("outputs to devices write through them; /dev/full fails") {
    const std::string dir = fresh_dir("devices");
    CHECK(run_knot("tracks dump --out /dev/null", "dump_null").status == 0);
    struct stat st {};
    REQUIRE(::stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    const auto full = run_knot("tracks dump --out /dev/full", "dump_full");
    CHECK(full.status == 1);
    CHECK(full.err == "knot: cannot write /dev/full: write failed: No space left on device\n");
    const auto plot = run_knot("plot fade --from 0 --to 10 --out /dev/full", "plot_full");
    CHECK(plot.status == 1);
    CHECK(plot.err == "knot: cannot write /dev/full: write failed: No space left on device\n");
    const auto y4m = run_knot("render --from 0 --to 1 --y4m /dev/full", "y4m_full");
    CHECK(y4m.status == 1);
    CHECK(y4m.err == "knot: cannot write /dev/full: write failed: No space left on device\n");

    // A symlinked output stays a link; its target gets the tracks.
    write_text(dir + "/target.tracks", "old");
    fs::create_symlink("target.tracks", dir + "/link.tracks");
    CHECK(run_knot("tracks dump --out '" + dir + "/link.tracks'", "dump_link").status == 0);
    CHECK(fs::is_symlink(dir + "/link.tracks"));
    CHECK(read_file(dir + "/target.tracks") == dumped_tracks());
}

TEST_CASE("render --y4m to a folder fails before the first frame") {
    const std::string dir = fresh_dir("y4m_folder");
    fs::create_directories(dir + "/video");
    const auto r =
        run_knot("render --out '" + dir + "/frames' --y4m '" + dir + "/video'", "y4m_folder");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: cannot write " + dir + "/video: Is a directory\n");
    CHECK(fs::is_empty(dir + "/frames"));
    CHECK(fs::is_empty(dir + "/video"));
}

TEST_CASE("--out's new folder holds a --wav or --video given inside it; a refused one leaves "
          "no folder") {
    const std::string dir = fresh_dir("out_holds_wav");
    for (const std::string& out : {dir + "/shots", dir + "/deep/er/", dir + "/./dot/."}) {
        CAPTURE(out);
        const auto r = run_knot("render --from 0 --to 1 --out '" + out + "' --wav '" + out +
                                    "/./a.wav' --y4m '" + out + "/v.y4m'",
                                "out_holds_wav");
        CHECK(r.status == 0);
        CHECK(r.err == "");
        CHECK(fs::is_regular_file(out + "/frame_00000.png"));
        CHECK(fs::is_regular_file(out + "/frame_00001.png"));
        CHECK(fs::file_size(out + "/a.wav") == 44 + 2 * 960 * 4);
        CHECK(fs::is_regular_file(out + "/v.y4m"));
    }
    // A --wav elsewhere still needs its own folder, and is refused before
    // --out's folder is made: outside it, beside it ("nearby" is not in
    // "near"), or in a folder under it.
    for (const std::string& wav :
         {dir + "/missing/a.wav", dir + "/nearby/a.wav", dir + "/near/sub/a.wav"}) {
        CAPTURE(wav);
        const auto r = run_knot(
            "render --from 0 --to 1 --out '" + dir + "/near' --wav '" + wav + "'", "out_holds_wav");
        CHECK(r.status == 1);
        CHECK(r.err == "knot: cannot write " + wav + ": No such file or directory\n");
        CHECK_FALSE(fs::exists(dir + "/near"));
    }
}

TEST_CASE("a reader that stops reading: knot says Broken pipe, exits 1 and leaves no temporary") {
    const std::string dir = fresh_dir("broken_pipe");
    REQUIRE(run_bash("set -o pipefail; " + kKnot + " tracks sample 2>'" + dir +
                     "/sample.err' | head -c 10 >/dev/null; "
                     "echo ${PIPESTATUS[0]} >'" +
                     dir + "/sample.status'") == 0);
    CHECK(read_file(dir + "/sample.status") == "1\n");
    CHECK(read_file(dir + "/sample.err") ==
          "knot: cannot write stdout: write failed: Broken pipe\n");

    // The case: a y4m stream cut after the header and a quarter of a frame.
    REQUIRE(run_bash(kKnot + " render --y4m - --out '" + dir + "/frames' --from 0 --to 600 2>'" +
                     dir + "/render.err' | head -c 24448 >/dev/null; echo ${PIPESTATUS[0]} >'" +
                     dir + "/render.status'") == 0);
    CHECK(read_file(dir + "/render.status") == "1\n");
    CHECK(read_file(dir + "/render.err") ==
          "knot: cannot write stdout: write failed: Broken pipe\n");
    CHECK(temporaries_in(dir + "/frames") == 0);
}

TEST_CASE("SIGTERM stops a render whose --y4m - reader has stopped reading") {
    const std::string dir = fresh_dir("blocked_pipe");
    // The reader (sleep) never reads: the pipe fills during frame 0 and the
    // write blocks. The signal must end knot while the reader still lives.
    const int s = run_bash(
        "d='" + dir +
        "'\n"
        "( " +
        kKnot +
        " render --y4m - --jobs 1 --out \"$d/frames\" --from 0 --to 600 2>\"$d/err\" & "
        "echo $! >\"$d/pid\"; wait $!; echo $? >\"$d/status\" ) | sleep 300 &\n"
        "reader=$!\n"
        "wait_for \"$d/frames/frame_00002.png\"\n"
        "sleep 0.3\n"
        "kill -TERM $(cat \"$d/pid\")\n"
        "wait_for \"$d/status\"\n"
        "if kill -0 $reader 2>/dev/null; then echo alive >\"$d/reader\"; kill $reader; fi\n"
        "wait\n");
    CHECK(s == 0);
    CHECK(read_file(dir + "/status") == "143\n");
    CHECK(read_file(dir + "/reader") == "alive\n");
    CHECK(read_file(dir + "/err") == interrupted_message(SIGTERM));
    CHECK(temporaries_in(dir + "/frames") == 0);
}

TEST_CASE("a signal ignored at start (nohup, a script's background job) stays ignored") {
    const std::string dir = fresh_dir("nohup");
    // SIGHUP ignored as nohup does: the hang-up comes as soon as a frame is on disk.
    const int s =
        run_bash("d='" + dir +
                 "'\n"
                 "trap '' HUP INT\n" +
                 kKnot +
                 " render --jobs 1 --out \"$d/frames\" --from 0 --to 40 --y4m \"$d/v.y4m\" "
                 ">/dev/null 2>\"$d/err\" &\n"
                 "p=$!\n"
                 "wait_for \"$d/frames/frame_00000.png\"\n"
                 "kill -HUP $p; kill -INT $p\n"
                 "wait $p; echo $? >\"$d/status\"\n");
    CHECK(s == 0);
    CHECK(read_file(dir + "/status") == "0\n");
    CHECK(read_file(dir + "/err") == "");
    int frames = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir + "/frames"))
        ++frames;
    CHECK(frames == 41);
    CHECK(fs::file_size(dir + "/v.y4m") > 0);
}

TEST_CASE("--tracks - is a file named '-', not stdout: an output to stdout is no clash with it") {
    const std::string dir = fresh_dir("tracks_dash");
    write_text(dir + "/-", "track fade q=8\n  0 1\n");
    REQUIRE(run_bash("cd '" + dir + "' && '" + std::string(KNOT_BINARY) +
                     "' tracks export-rocket - --tracks - >out.rocket 2>err; echo $? >status") ==
            0);
    CHECK(read_file(dir + "/status") == "0\n");
    CHECK(read_file(dir + "/out.rocket").rfind("<?xml", 0) == 0);
    CHECK(read_file(dir + "/-") == "track fade q=8\n  0 1\n");
}

TEST_CASE("an output that is an input or another output is a usage error; nothing changes") {
    const std::string dir = fresh_dir("clash");
    const std::string d = "'" + dir + "/";
    const std::string tracks = dumped_tracks();
    write_text(dir + "/my.tracks", tracks);
    write_text(dir + "/mine", tracks);
    fs::create_symlink("my.tracks", dir + "/link.tracks");
    fs::create_hard_link(dir + "/my.tracks", dir + "/hard.tracks");
    write_text(dir + "/song.wav", "not touched");
    fs::create_symlink("new.wav", dir + "/dangling.wav"); // to a file not there yet
    const std::string in = " --tracks " + d + "my.tracks'";
    struct Case {
        std::string args; // after knot
        std::string err;  // after "knot: ", DIR/ standing for the folder
    };
    const std::vector<Case> cases = {
        {"render --from 0 --to 1 --wav " + d + "my.tracks'" + in,
         "--wav DIR/my.tracks is the input --tracks DIR/my.tracks: knot never writes over its "
         "inputs (see knot render --help)"},
        // The same file by another name: a symlink, a hard link, a ./ path.
        {"render --from 0 --to 1 --y4m " + d + "link.tracks'" + in,
         "--y4m DIR/link.tracks is the input --tracks DIR/my.tracks: knot never writes over its "
         "inputs (see knot render --help)"},
        {"render --from 0 --to 1 --y4m " + d + "hard.tracks'" + in,
         "--y4m DIR/hard.tracks is the input --tracks DIR/my.tracks: knot never writes over its "
         "inputs (see knot render --help)"},
        {"render --from 0 --to 1 --music " + d + "song.wav' --wav " + d + "./song.wav'",
         "--wav DIR/./song.wav is the input --music DIR/song.wav: knot never writes over its "
         "inputs (see knot render --help)"},
        {"render --from 0 --to 1 --texture tunnel.wall=" + d + "t.png' --y4m " + d + "t.png'",
         "--y4m DIR/t.png is the input --texture DIR/t.png: knot never writes over its inputs "
         "(see knot render --help)"},
        // Two outputs, neither there yet, one name: one would be lost.
        {"render --from 0 --to 1 --y4m " + d + "v.out' --wav " + d + "v.out'",
         "--y4m DIR/v.out and --wav DIR/v.out are the same file: each output needs its own (see "
         "knot render --help)"},
        {"render --from 0 --to 1 --video " + d + "v.mp4' --y4m " + d + "../clash/v.mp4'",
         "--video DIR/v.mp4 and --y4m DIR/../clash/v.mp4 are the same file: each output needs "
         "its own (see knot render --help)"},
        // A link to nothing yet names the file it will make.
        {"render --from 0 --to 1 --y4m " + d + "dangling.wav' --wav " + d + "new.wav'",
         "--y4m DIR/dangling.wav and --wav DIR/new.wav are the same file: each output needs its "
         "own (see knot render --help)"},
        // /dev/stdout is what "-" is (here the file run_knot sends stdout to).
        {"render --from 0 --to 0 --y4m - --wav /dev/stdout",
         "--y4m - and --wav /dev/stdout are the same file: each output needs its own (see knot "
         "render --help)"},
        {"render --from 0 --to 0 --y4m - --wav -",
         "--y4m - and --wav - cannot both write to stdout (see knot render --help)"},
        {"render --from 0 --to 0 --video - --wav -",
         "--video - and --wav - cannot both write to stdout (see knot render --help)"},
        // plot writes a name without an extension too.
        {"plot fade --out " + d + "mine' --tracks " + d + "mine'",
         "--out DIR/mine is the input --tracks DIR/mine: knot never writes over its inputs (see "
         "knot plot --help)"},
        {"tracks export-rocket " + d + "my.rocket' --tracks " + d + "my.rocket'",
         "DIR/my.rocket is the input --tracks DIR/my.rocket: knot never writes over its inputs "
         "(see knot tracks export-rocket --help)"},
        {"tracks import-rocket " + d + "my.rocket' --out " + d + "my.rocket'",
         "--out DIR/my.rocket is the input DIR/my.rocket: knot never writes over its inputs (see "
         "knot tracks import-rocket --help)"},
    };
    // my.rocket: a Rocket project, and the input of the last two cases.
    REQUIRE(run_knot("tracks export-rocket " + d + "my.rocket'", "clash").status == 0);
    const std::string rocket = read_file(dir + "/my.rocket");
    for (const Case& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot(c.args + " </dev/null", "clash");
        std::string err = "knot: " + c.err + "\n";
        for (std::size_t at; (at = err.find("DIR/")) != std::string::npos;)
            err.replace(at, 3, dir);
        CHECK(r.status == 2);
        CHECK(r.err == err);
        CHECK(r.out == "");
    }
    CHECK(read_file(dir + "/my.tracks") == tracks);
    CHECK(read_file(dir + "/mine") == tracks);
    CHECK(fs::is_symlink(dir + "/link.tracks"));
    CHECK(read_file(dir + "/song.wav") == "not touched");
    CHECK(read_file(dir + "/my.rocket") == rocket);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"dangling.wav", "hard.tracks", "link.tracks", "mine",
                                            "my.rocket", "my.tracks", "song.wav"});

    // Reading the --tracks file and replacing it with the Rocket keys merged
    // in is an update, not a clash: the file is read whole first.
    const auto update = run_knot(
        "tracks import-rocket " + d + "my.rocket' --out " + d + "my.tracks'" + in, "clash");
    CHECK(update.status == 0);
    CHECK(update.err.find("wrote " + dir + "/my.tracks") != std::string::npos);
}

TEST_CASE("a file written to stdout is all that goes to stdout") {
    // The summary line goes with a file's name only; after a PNG or WAV on
    // stdout it would corrupt it.
    const auto plot = run_knot("plot fade --from 0 --to 10 --out -", "stdout_plot");
    CHECK(plot.status == 0);
    REQUIRE(plot.out.size() > 20);
    CHECK(plot.out.substr(0, 8) == "\x89PNG\r\n\x1a\n");
    CHECK(plot.out.substr(plot.out.size() - 8, 4) == "IEND");
    const auto wav = run_knot("render --from 0 --to 1 --wav -", "stdout_wav");
    CHECK(wav.status == 0);
    CHECK(wav.out.size() == 44 + 2 * 960 * 4); // the header and two frames of 16-bit stereo
    CHECK(wav.out.substr(0, 4) == "RIFF");
}

TEST_CASE("SIGTERM stops a render waiting for a FIFO's reader, and a --wav - whose reader stopped "
          "reading") {
    const std::string dir = fresh_dir("fifo_wait");
    // Nobody opens the FIFO. The signal comes once knot watches for signals
    // (its main thread blocks them: SigBlk in /proc), so it must be the
    // command that stops, not the signal's default action.
    // A PNG frame's name may be a FIFO too (on one of two workers).
    fs::create_directories(dir + "/frames");
    REQUIRE(::mkfifo((dir + "/frames/frame_00002.png").c_str(), 0644) == 0);
    for (const std::string output :
         {"--y4m \"$d/fifo\"", "--wav \"$d/fifo\"", "--out \"$d/frames\" --jobs 2"}) {
        CAPTURE(output);
        fs::remove_all(dir + "/fifo");
        REQUIRE(::mkfifo((dir + "/fifo").c_str(), 0644) == 0);
        const int s =
            run_bash("d='" + dir + "'\n" + kKnot + " render " + output +
                     " --from 0 --to 10 >/dev/null 2>\"$d/err\" &\n"
                     "p=$!\n"
                     "i=0; until grep -q '^SigBlk:.*[1-9a-f]' /proc/$p/status 2>/dev/null || "
                     "[ $i -ge 2000 ]; do sleep 0.01; i=$((i+1)); done\n"
                     "sleep 0.2\n"
                     "kill -TERM $p\n"
                     "i=0; while kill -0 $p 2>/dev/null && [ $i -lt 500 ]; do sleep 0.01; "
                     "i=$((i+1)); done\n"
                     "kill -KILL $p 2>/dev/null\n"
                     "wait $p; echo $? >\"$d/status\"\n");
        CHECK(s == 0);
        CHECK(read_file(dir + "/status") == "143\n");
        CHECK(read_file(dir + "/err") == interrupted_message(SIGTERM));
    }
    CHECK(temporaries_in(dir) == 0);
    CHECK(temporaries_in(dir + "/frames") == 0);

    // The reader takes the WAV's first bytes, then reads no more: the pipe
    // fills and knot's write waits.
    const int s = run_bash(
        "d='" + dir + "'\n( " + kKnot +
        " render --wav - --from 0 --to 2000 2>\"$d/err\" & echo $! >\"$d/pid\"; wait $!; "
        "echo $? >\"$d/status2\" ) | { head -c 100 >/dev/null; echo >\"$d/got\"; exec sleep 30; } "
        "&\n"
        "reader=$!\n"
        "wait_for \"$d/got\"\n"
        "sleep 0.3\n"
        "kill -TERM $(cat \"$d/pid\")\n"
        "i=0; while [ ! -e \"$d/status2\" ] && [ $i -lt 500 ]; do sleep 0.01; i=$((i+1)); "
        "done\n"
        "kill -KILL $(cat \"$d/pid\") 2>/dev/null\n"
        "kill $reader 2>/dev/null\n"
        "wait\n");
    CHECK(s == 0);
    REQUIRE(exists(dir + "/status2"));
    CHECK(read_file(dir + "/status2") == "143\n");
    CHECK(read_file(dir + "/err") == interrupted_message(SIGTERM));
}

TEST_CASE("--out a symlink to nothing, or a folder under one, or under a file: one line saying "
          "so, nothing made") {
    const std::string dir = fresh_dir("out_dangling");
    fs::create_symlink(dir + "/nowhere/frames", dir + "/link");
    write_text(dir + "/file", "x");
    const auto r = run_knot("render --from 0 --to 0 --out '" + dir + "/link'", "out_dangling");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: cannot write " + dir + "/link: it is a symlink to nothing (" + dir +
                       "/nowhere/frames)\n");
    // Beneath it, and for export-rocket's folder and play's --shots alike
    // (create_directories said "File exists", "Not a directory").
    const std::string below = "'" + dir + "/link/x'";
    const std::string under =
        dir + "/link/x: " + dir + "/link is a symlink to nothing (" + dir + "/nowhere/frames)\n";
    CHECK(run_knot("render --from 0 --to 0 --out " + below, "out_dangling_below").err ==
          "knot: cannot write " + under);
    CHECK(run_knot("tracks export-rocket '" + dir + "/x.rocket' --track-files " + below,
                   "out_dangling_export")
              .err == "knot: cannot write " + under);
    CHECK(run_knot("render --from 0 --to 0 --out '" + dir + "/file/..'", "out_file_parent").err ==
          "knot: cannot write " + dir + "/file/..: " + dir + "/file is a file, not a folder\n");
    // A loop of symlinks is named as one, itself or above.
    fs::create_symlink(dir + "/loop2", dir + "/loop1");
    fs::create_symlink(dir + "/loop1", dir + "/loop2");
    CHECK(run_knot("render --from 0 --to 0 --out '" + dir + "/loop1/x'", "out_loop").err ==
          "knot: cannot write " + dir + "/loop1/x: " + dir + "/loop1 is a symlink loop\n");
    CHECK_FALSE(exists(dir + "/nowhere"));
    CHECK_FALSE(exists(dir + "/x.rocket"));
}

TEST_CASE("a binary stream to stdout on a terminal, and render --out -, are usage errors") {
    const std::string dir = fresh_dir("tty_stdout");
    CHECK(run_knot("render --out - --from 0 --to 0", "out_dash").err ==
          "knot: --out -: --out names the folder for the PNG frames (--y4m -, --wav - and --video "
          "- write to stdout) (see knot render --help)\n");
    CHECK_FALSE(exists("-"));
    // A terminal for stdout: script(1) gives the command one.
    if (run_bash("command -v script >/dev/null") != 0) {
        MESSAGE("script(1) not found: the terminal case is not run");
        return;
    }
    for (const std::string args : {"render --from 0 --to 1 --y4m", "render --from 0 --to 1 --wav",
                                   "render --from 0 --to 1 --video", "plot fade --out"}) {
        CAPTURE(args);
        REQUIRE(run_bash("script -qec \"" + kKnot + " " + args +
                         " -; echo status=\\$?\" /dev/null >'" + dir + "/tty' </dev/null") == 0);
        const std::string command = args.substr(0, args.find(' '));
        const std::string flag = args.substr(args.rfind(' ') + 1);
        CHECK(read_file(dir + "/tty") == "knot: " + flag +
                                             " -: stdout is a terminal; redirect it to a file "
                                             "or a pipe (see knot " +
                                             command + " --help)\r\nstatus=2\r\n");
    }
}

TEST_CASE("a read-only output file is refused, not replaced behind its back, root or not") {
    // Root may write anything, so the file's mode is checked by knot itself:
    // run as the current user (root where the tests run as root), and, as
    // root, as nobody too, in a folder anyone may write (so only the file's
    // own mode protects it). Nobody's folder and copy of knot are under /tmp:
    // the build may sit where only root can enter (a clone in /root).
    struct Run {
        std::string prefix, knot, dir;
    };
    std::vector<Run> runs = {{"", KNOT_BINARY, fresh_dir("read_only")}};
    std::string nobody_home;
    if (::geteuid() == 0) {
        char name[] = "/tmp/knot-read-only-XXXXXX";
        REQUIRE(::mkdtemp(name) != nullptr);
        nobody_home = name;
        ::chmod(name, 0755);
        fs::copy_file(KNOT_BINARY, nobody_home + "/knot");
        fs::create_directory(nobody_home + "/out");
        runs.push_back({"setpriv --reuid=nobody --regid=nogroup --clear-groups",
                        nobody_home + "/knot", nobody_home + "/out"});
    }
    for (const Run& run : runs) {
        const std::string& dir = run.dir;
        ::chmod(dir.c_str(), 0777);
        struct Output {
            std::string args, name;
        };
        for (const Output& o : std::vector<Output>{
                 {"tracks dump --out '" + dir + "/ro.png'", "ro.png"},
                 {"render --from 0 --to 0 --wav '" + dir + "/ro.wav'", "ro.wav"},
                 {"render --from 0 --to 0 --y4m '" + dir + "/ro.y4m'", "ro.y4m"},
                 {"plot fade --from 0 --to 5 --out '" + dir + "/ro.png'", "ro.png"}}) {
            const std::string& args = o.args;
            CAPTURE(run.prefix);
            CAPTURE(args);
            const std::string file = dir + "/" + o.name;
            write_text(file, "protected");
            ::chmod(file.c_str(), 0444);
            const std::string err = output_dir() + "/read_only.err";
            const int raw = std::system((run.prefix + " '" + run.knot + "' " + args +
                                         " >/dev/null 2>'" + err + "' </dev/null")
                                            .c_str());
            CHECK(WIFEXITED(raw));
            CHECK(WEXITSTATUS(raw) == 1);
            CHECK(read_file(err) == "knot: cannot write " + file +
                                        ": the file is read-only (no write permission "
                                        "for anyone)\n");
            CHECK(read_file(file) == "protected");
            CHECK(temporaries_in(dir) == 0);
            fs::remove(file);
        }
    }
    if (!nobody_home.empty()) fs::remove_all(nobody_home);
}

TEST_CASE("a folder that refuses new files (/proc/self): the error names the output and why") {
    const std::string why =
        ": cannot create a temporary file beside it (No such file or directory)";
    for (const char* args :
         {"tracks dump --out /proc/self/mem", "render --from 0 --to 0 --wav /proc/self/mem",
          "render --from 0 --to 0 --y4m /proc/self/mem",
          "plot fade --from 0 --to 5 --out /proc/self/mem"}) {
        CAPTURE(args);
        const auto r = run_knot(args, "proc_self");
        CHECK(r.status == 1);
        CHECK(r.err == "knot: cannot write /proc/self/mem" + why + "\n");
    }
    // PNG frames into such a folder fail before the first frame, naming it.
    const auto r = run_knot("render --from 0 --to 0 --out /proc/self", "proc_self");
    CHECK(r.status == 1);
    CHECK(r.err == "knot: cannot write /proc/self/frame_00000.png" + why + "\n");
}

TEST_CASE("a file-size limit (ulimit -f) fails the write: one line naming the output, exit 1, "
          "no temporary") {
    const std::string dir = fresh_dir("fsize");
    // bash's ulimit -f counts 1024-byte blocks and sets RLIMIT_FSIZE in the
    // child just before knot starts. Without knot ignoring SIGXFSZ the first
    // write past the limit would kill it and leave its temporary behind.
    struct Case {
        std::string args, output;
        int kib;
    };
    const Case cases[] = {
        {"render --from 0 --to 3 --y4m \"$d/v.y4m\"", "/v.y4m", 8}, // 96000 bytes a frame
        {"render --from 0 --to 200 --wav \"$d/w.wav\"", "/w.wav", 8},
        {"plot fade --out \"$d/p.png\"", "/p.png", 8},
        {"tracks dump --out \"$d/d.tracks\"", "/d.tracks", 8},
        {"tracks export-rocket \"$d/r.rocket\"", "/r.rocket", 8},
    };
    for (const Case& c : cases) {
        CAPTURE(c.args);
        // stderr goes through cat, which the limit does not reach.
        REQUIRE(run_bash("d='" + dir + "'\n( ulimit -f " + std::to_string(c.kib) + "; exec " +
                         kKnot + " " + c.args +
                         " 2>&1 >/dev/null ) | cat >\"$d/../fsize.err\"; echo "
                         "${PIPESTATUS[0]} >\"$d/../fsize.status\"\n") == 0);
        CHECK(read_file(dir + "/../fsize.status") == "1\n");
        const std::string err = read_file(dir + "/../fsize.err");
        // export-rocket's notes come first; the error is the last line.
        const std::string last = err.substr(err.rfind('\n', err.size() - 2) + 1);
        CHECK(last == "knot: cannot write " + dir + c.output + ": write failed: File too large\n");
        CHECK_FALSE(exists(dir + c.output));
        CHECK(fs::is_empty(dir)); // no temporary
    }
    // PNG frames into a folder: the first frame over 3 KiB fails; the ones
    // before it are whole, and no temporary is left.
    REQUIRE(
        run_bash("d='" + dir + "'\n( ulimit -f 3; exec " + kKnot +
                 " render --jobs 1 --from 0 --to 40 --out \"$d/png\" ) >/dev/null 2>\"$d/err\"; "
                 "echo $? >\"$d/../fsize.status\"\n") == 0);
    CHECK(read_file(dir + "/../fsize.status") == "1\n");
    const std::string err = read_file(dir + "/err");
    CHECK(line_count(err) == 1);
    CHECK(err.rfind("knot: cannot write " + dir + "/png/frame_000", 0) == 0);
    CHECK(err.find(".png: write failed: File too large\n") != std::string::npos);
    CHECK(temporaries_in(dir + "/png") == 0);
    int frames = 0;
    for (const auto& e : fs::directory_iterator(dir + "/png")) {
        CHECK(fs::file_size(e.path()) <= 3 * 1024);
        ++frames;
    }
    CHECK(frames > 0);
    CHECK(frames < 41);
}

TEST_CASE("every kind of output to a full disk (/dev/full, or stdout on it): one line, exit 1") {
    const std::string dir = fresh_dir("dev_full");
    struct Case {
        std::string args, shown;
    };
    std::vector<Case> cases = {
        {"render --from 0 --to 1 --wav /dev/full", "/dev/full"},
        {"render --from 0 --to 1 --y4m - >/dev/full", "stdout"},
        {"render --from 0 --to 1 --wav - >/dev/full", "stdout"},
        {"plot fade --from 0 --to 10 --out - >/dev/full", "stdout"},
        {"tracks dump >/dev/full", "stdout"},
        {"tracks export-rocket '" + dir + "/r.rocket' >/dev/full 2>/dev/null; " + kKnot +
             " tracks import-rocket '" + dir + "/r.rocket' >/dev/full",
         "stdout"},
    };
    if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
        cases.push_back({"render --from 0 --to 1 --video /dev/full", "/dev/full"});
        cases.push_back({"render --from 0 --to 1 --video - >/dev/full", "stdout"});
    }
    for (const Case& c : cases) {
        CAPTURE(c.args);
        REQUIRE(run_bash(kKnot + " " + c.args + " 2>'" + dir + "/err'; echo $? >'" + dir +
                         "/status'") == 0);
        CHECK(read_file(dir + "/status") == "1\n");
        const std::string err = read_file(dir + "/err");
        const std::string last = err.substr(err.rfind('\n', err.size() - 2) + 1);
        CHECK(last ==
              "knot: cannot write " + c.shown + ": write failed: No space left on device\n");
    }
}

TEST_CASE("a PNG frame --out writes is a clash too: named like another path, or linked to one") {
    const std::string dir = fresh_dir("frame_clash");
    const std::string tracks = "track fade q=8\n  0 1\n";
    write_text(dir + "/frame_00001.png", tracks);
    write_text(dir + "/in.tracks", tracks);
    fs::create_symlink("in.tracks", dir + "/frame_00002.png"); // a frame that is the input
    struct Case {
        std::string args, err;
    };
    const Case cases[] = {
        {"--from 0 --to 1 --tracks '" + dir + "/frame_00001.png'",
         "knot: --out " + dir + "/frame_00001.png is the input --tracks " + dir +
             "/frame_00001.png: knot never writes over its inputs (see knot render --help)\n"},
        {"--from 2 --to 2 --tracks '" + dir + "/in.tracks'",
         "knot: --out " + dir + "/frame_00002.png is the input --tracks " + dir +
             "/in.tracks: knot never writes over its inputs (see knot render --help)\n"},
        {"--from 0 --to 0 --y4m '" + dir + "/frame_00000.png'",
         "knot: --out " + dir + "/frame_00000.png and --y4m " + dir +
             "/frame_00000.png are the same file: each output needs its own (see knot render "
             "--help)\n"},
        {"--from 0 --to 0 --wav '" + dir + "/./frame_00000.png'",
         "knot: --out " + dir + "/frame_00000.png and --wav " + dir +
             "/./frame_00000.png are the same file: each output needs its own (see knot render "
             "--help)\n"},
        {"--trail --from 780 --to 920 --tracks '" + dir + "/trail_00780_00920.png'",
         "knot: --out " + dir + "/trail_00780_00920.png is the input --tracks " + dir +
             "/trail_00780_00920.png: knot never writes over its inputs (see knot render "
             "--help)\n"},
    };
    write_text(dir + "/trail_00780_00920.png", tracks);
    for (const Case& c : cases) {
        CAPTURE(c.args);
        const auto r = run_knot("render --out '" + dir + "' " + c.args, "frame_clash");
        CHECK(r.status == 2);
        CHECK(r.err == c.err);
    }
    // Nothing was written: the inputs are as they were, no frame 0 appeared.
    CHECK(read_file(dir + "/frame_00001.png") == tracks);
    CHECK(read_file(dir + "/in.tracks") == tracks);
    CHECK(fs::is_symlink(dir + "/frame_00002.png"));
    CHECK_FALSE(exists(dir + "/frame_00000.png"));
    // A frame outside the range is no clash: frame 1 stays, frames 3 and 4 are written.
    const auto r = run_knot("render --out '" + dir + "' --from 3 --to 4 --tracks '" + dir +
                                "/frame_00001.png'",
                            "frame_clash_ok");
    CHECK(r.status == 0);
    CHECK(read_file(dir + "/frame_00001.png") == tracks);
}

TEST_CASE("a closed stderr or stdout is never the number of an output file") {
    const std::string dir = fresh_dir("closed_streams");
    // export-rocket's notes go to stderr while its .track files are open.
    REQUIRE(run_bash(kKnot + " tracks export-rocket --track-files '" + dir +
                     "/t' >/dev/null 2>&-; echo $? >'" + dir + "/status'") == 0);
    CHECK(read_file(dir + "/status") == "0\n");
    int files = 0;
    for (const auto& e : fs::directory_iterator(dir + "/t")) {
        CAPTURE(e.path());
        const std::string bytes = read_file(e.path().string());
        REQUIRE(bytes.size() >= 4);
        const std::size_t keys = static_cast<unsigned char>(bytes[0]) |
                                 static_cast<std::size_t>(static_cast<unsigned char>(bytes[1]))
                                     << 8;
        CHECK(bytes.size() == 4 + 9 * keys); // the count, then 9 bytes a key: nothing else
        ++files;
    }
    CHECK(files == 90);
    // stdout closed: the summary cannot be printed (exit 1), the PNG is whole.
    REQUIRE(run_bash(kKnot + " plot fade --from 0 --to 10 --out '" + dir + "/p.png' >&- 2>'" + dir +
                     "/err'; echo $? >'" + dir + "/status'") == 0);
    CHECK(read_file(dir + "/status") == "1\n");
    CHECK(read_file(dir + "/err") ==
          "knot: cannot write stdout: write failed: Bad file descriptor\n");
    CHECK(read_file(dir + "/p.png").substr(1, 3) == "PNG");
    CHECK(read_file(dir + "/p.png").find("knot plot:") == std::string::npos);
}
