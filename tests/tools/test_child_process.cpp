// Child processes that misbehave as a broken ffmpeg would: one that stops
// reading and never exits (silent or printing) is killed after the stall
// limit, and one that exits while a program it started in the background
// holds its pipes open is waited for at once, that program killed with it.
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/child_process.hpp"
#include "tools/video_export.hpp"

#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace knot::test;
using knot::cli::ChildProcess;

TEST_CASE("a child that stops reading and never exits is killed after the stall limit") {
    // Silent, or printing for ever (before, its output counted as progress
    // and filled knot's memory): it takes no input either way.
    for (const char* script : {"exec sleep 30", "exec cat /dev/zero"}) {
        CAPTURE(script);
        ChildProcess child("/bin/sh", {"sh", "-c", script}, 1);
        child.set_stall_limit(200);
        child.send(0, std::vector<std::uint8_t>(1 << 20, 'y')); // far more than a pipe holds
        CHECK_FALSE(child.pump([&] { return child.queued(0) == 0; }, [] {}));
        CHECK(child.stalled());
        CHECK(child.out().size() <= 64 * 1024);
        CHECK(child.wait([] {}) == 128 + 9); // SIGKILL
    }
}

TEST_CASE("a child that exits while its background program holds the pipes: its status at once, "
          "the program killed") {
    std::signal(SIGPIPE, SIG_IGN); // as in knot: the shell's exit breaks the pipe
    const std::string dir = fresh_dir("child_background");
    // The subshell holds the child's stdout and stderr. Without the group
    // killed, wait() read on until it closed them, a second later, after it
    // had written `late`.
    ChildProcess child("/bin/sh", {"sh", "-c", "(sleep 1; echo late >'" + dir + "/late') & exit 3"},
                       1);
    child.send(0, std::vector<std::uint8_t>(1 << 20, 'y')); // the shell never reads it
    CHECK(child.wait([] {}) == 3);
    CHECK_FALSE(child.stalled());
    CHECK_FALSE(exists(dir + "/late"));
}

TEST_CASE("VideoExport: an ffmpeg that never reads fails the export after the stall limit, "
          "nothing left") {
    const std::string dir = fresh_dir("video_stall");
    const std::string bin = fresh_dir("video_stall_bin");
    write_text(bin + "/ffmpeg", "#!/bin/sh\nexec sleep 30\n");
    ::chmod((bin + "/ffmpeg").c_str(), 0755);
    std::string what;
    try {
        knot::cli::VideoExport mp4(
            bin + "/ffmpeg", dir + "/v.mp4", "YUV4MPEG2 W320 H200\n", 10, [] {}, 300);
        mp4.write_frame(std::vector<std::uint8_t>(1 << 20, 0), [] {});
    } catch (const std::runtime_error& e) {
        what = e.what();
    }
    CHECK(what == "ffmpeg failed: no progress for 300 ms (it took no input, or printed nothing "
                  "and did not exit); it was killed");
    CHECK(std::filesystem::is_empty(dir)); // no v.mp4, no temporary
}
