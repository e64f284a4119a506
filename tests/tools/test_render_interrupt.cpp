// `knot render` killed midway: it exits 128 + signal, and every file in the
// output folder is a whole frame_NNNNN.png (no truncated PNG, no temporary
// file, no half-written video).
#include "tests/support/files.hpp"
#include "tests/tools/image.hpp"
#include "tests/tools/tools_test_util.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

using namespace knot::test;

namespace {

// The names in a folder, sorted.
std::vector<std::string> sorted_names(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

TEST_CASE("render interrupted by SIGTERM leaves only whole frames and no video") {
    const std::string dir = fresh_dir("interrupt");
    const std::string status = dir + "/../interrupt.status";
    // The whole demo on one job; the signal comes as soon as the first frame
    // is on disk (so the command is surely past its set-up), thousands of
    // frames before the end.
    const std::string cmd = "sh -c '\"" + std::string(KNOT_BINARY) + "\" render --jobs 1 --out \"" +
                            dir + "\" --y4m \"" + dir + ".y4m\" >/dev/null 2>\"" + dir +
                            ".err\" & p=$!; "
                            "i=0; while [ ! -e \"" +
                            dir +
                            "/frame_00000.png\" ] && [ $i -lt 2000 ]; do "
                            "sleep 0.01; i=$((i+1)); done; "
                            "kill -TERM $p; wait $p; echo $? >\"" +
                            status + "\"'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    CHECK(read_file(status) == "143\n");
    CHECK(read_file(dir + ".err") == interrupted_message(SIGTERM));
    CHECK_FALSE(std::filesystem::exists(dir + ".y4m"));
    auto is_frame_name = [](const std::string& n) {
        if (n.size() != 15 || n.rfind("frame_", 0) != 0 || n.substr(11) != ".png") return false;
        for (std::size_t i = 6; i < 11; ++i)
            if (n[i] < '0' || n[i] > '9') return false;
        return true;
    };
    int frames = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        CAPTURE(name);
        CHECK(is_frame_name(name));
        const Image img = load_png(entry.path().string());
        CHECK(img.w == 320);
        CHECK(img.h == 200);
        ++frames;
    }
    CHECK(frames < 3450); // it really was stopped midway
}

TEST_CASE("render interrupted while it makes the soundtrack: no WAV, exit 128 + signal") {
    const std::string dir = fresh_dir("interrupt_wav");
    // One picture (--step 4750: frame 0) into a FIFO and the sound of the
    // whole demo: once the reader has frame 0 (a 43-byte header, "FRAME\n"
    // and 320x200 4:2:0 samples), knot is making the soundtrack, which takes
    // a good part of a second.
    const std::string script =
        "d='" + dir + "'\nmkfifo \"$d/v.y4m\"\n'" + std::string(KNOT_BINARY) +
        "' render --step 4750 --y4m \"$d/v.y4m\" --wav \"$d/w.wav\" >/dev/null 2>\"$d/err\" &\n"
        "p=$!\n"
        "exec 3<\"$d/v.y4m\"\n"
        "head -c 96049 <&3 >/dev/null\n"
        "kill -TERM $p\n"
        "cat <&3 >/dev/null\n"
        "wait $p; echo $? >\"$d/../interrupt_wav.status\"\n";
    write_text(dir + "/../interrupt_wav.sh", script);
    REQUIRE(std::system(("bash '" + dir + "/../interrupt_wav.sh'").c_str()) == 0);
    CHECK(read_file(dir + "/../interrupt_wav.status") == "143\n");
    CHECK(read_file(dir + "/err") == interrupted_message(SIGTERM));
    CHECK(sorted_names(dir) ==
          std::vector<std::string>{"err", "v.y4m"}); // the FIFO stays, nothing else
}

TEST_CASE("SIGQUIT, SIGUSR1, SIGUSR2 and SIGALRM stop a render as SIGTERM does") {
    // Each of them ends a process by its default action; knot cleans up
    // first. `env --default-signal=QUIT`: a script's background job starts
    // with SIGQUIT ignored, and knot keeps an ignored signal ignored.
    const std::pair<const char*, int> signals[] = {
        {"QUIT", SIGQUIT}, {"USR1", SIGUSR1}, {"USR2", SIGUSR2}, {"ALRM", SIGALRM}};
    for (const auto& signal : signals) {
        // Not a structured binding: clang 14 cannot capture one in CAPTURE's lambda.
        const char* const name = signal.first;
        const int number = signal.second;
        CAPTURE(name);
        const std::string dir = fresh_dir(std::string("interrupt_") + name);
        REQUIRE(run_bash("d='" + dir + "'\nenv --default-signal=QUIT '" + std::string(KNOT_BINARY) +
                         "' render --jobs 1 --out \"$d/frames\" --y4m \"$d/v.y4m\" --wav "
                         "\"$d/w.wav\" >/dev/null 2>\"$d/err\" &\n"
                         "p=$!\nwait_for \"$d/frames/frame_00001.png\"\nkill -" +
                         std::string(name) + " $p\nwait $p; echo $? >\"$d/status\"\n") == 0);
        CHECK(read_file(dir + "/status") == std::to_string(128 + number) + "\n");
        CHECK(read_file(dir + "/err") == interrupted_message(number));
        CHECK(sorted_names(dir) ==
              std::vector<std::string>{"err", "frames", "status"}); // no video, no temp
        for (const auto& entry : std::filesystem::directory_iterator(dir + "/frames"))
            CHECK(entry.path().extension() == ".png");
    }
}

TEST_CASE("SIGQUIT stops a render blocked on a --y4m - reader that stopped reading") {
    const std::string dir = fresh_dir("interrupt_quit_pipe");
    // The reader (sleep) never reads: the pipe fills during frame 0.
    REQUIRE(run_bash(
                "d='" + dir + "'\n( env --default-signal=QUIT '" + std::string(KNOT_BINARY) +
                "' render --y4m - --jobs 1 --out \"$d/frames\" --from 0 --to 600 "
                "2>\"$d/err\" & echo $! >\"$d/pid\"; wait $!; echo $? >\"$d/status\" ) | "
                "sleep 30 &\n"
                "reader=$!\nwait_for \"$d/frames/frame_00002.png\"\nsleep 0.3\n"
                "kill -QUIT $(cat \"$d/pid\")\nwait_for \"$d/status\"\nkill $reader\nwait\n") == 0);
    CHECK(read_file(dir + "/status") == "131\n");
    CHECK(read_file(dir + "/err") == interrupted_message(SIGQUIT));
    for (const auto& entry : std::filesystem::directory_iterator(dir + "/frames"))
        CHECK(entry.path().extension() == ".png");
}

TEST_CASE("a CPU-time limit (ulimit -S -t 1) stops a long render like a signal: 128 + SIGXCPU") {
    const std::string dir = fresh_dir("interrupt_cpu");
    // The soft limit sends SIGXCPU after one second of CPU time, thousands
    // of frames before the end; its default action would dump core and leave
    // the video's temporary behind.
    REQUIRE(run_bash("d='" + dir + "'\n( ulimit -S -t 1; exec '" + std::string(KNOT_BINARY) +
                     "' render --jobs 1 --out \"$d/frames\" --y4m \"$d/v.y4m\" ) >/dev/null "
                     "2>\"$d/err\"; echo $? >\"$d/status\"\n") == 0);
    CHECK(read_file(dir + "/status") == std::to_string(128 + SIGXCPU) + "\n");
    CHECK(read_file(dir + "/err") == interrupted_message(SIGXCPU));
    CHECK(sorted_names(dir) ==
          std::vector<std::string>{"err", "frames", "status"}); // no video, no temp
}
