// Child processes that misbehave as a broken ffmpeg would: one that stops
// reading and never exits (silent or printing), or that prints for ever once
// its input has ended, is killed after the stall limit, and one that exits while a program it
// started in the background holds its pipes open is waited for at once, that program killed with
// it.
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/child_process.hpp"
#include "tools/video_export.hpp"

#include <doctest/doctest.h>

#include <chrono>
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
    // The background program holds the child's stdout and stderr. Without
    // the group killed, wait() read on until it closed them, 30 s later.
    ChildProcess child("/bin/sh", {"sh", "-c", lingering_program(dir + "/pid") + " exit 3"}, 1);
    const auto started = std::chrono::steady_clock::now();
    child.send(0, std::vector<std::uint8_t>(1 << 20, 'y')); // the shell never reads it
    CHECK(child.wait([] {}) == 3);
    CHECK_FALSE(child.stalled());
    CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(25));
    CHECK(lingering_program_gone(dir + "/pid"));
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
    CHECK(what == "ffmpeg failed: no progress for 300 ms (it took no input, or did not exit once "
                  "its input had ended); it was killed");
    CHECK(std::filesystem::is_empty(dir)); // no v.mp4, no temporary
}

namespace {

// An on_wait that gives up after 20 s, so that a wait the stall limit fails
// to end fails the test instead of hanging it (the limits below are 300 ms).
std::function<void()> give_up_after_20s() {
    const auto start = std::chrono::steady_clock::now();
    return [start] {
        if (std::chrono::steady_clock::now() - start > std::chrono::seconds(20))
            throw std::runtime_error("still waiting after 20 s");
    };
}

// A program that reads its stdin to the end, then prints for ever.
const char* const kPrintsForEver = "cat >/dev/null; exec yes frame=1";

} // namespace

TEST_CASE("a child that prints for ever once its input has ended is killed after the stall "
          "limit") {
    // Before, what it printed counted as progress while wait() waited for it
    // to exit: knot waited until Ctrl-C.
    ChildProcess child("/bin/sh", {"sh", "-c", kPrintsForEver}, 1);
    child.set_stall_limit(1000); // time for a loaded machine to start it and let it print
    child.send(0, std::vector<std::uint8_t>(1000, 'y'));
    int status = -1;
    try {
        status = child.wait(give_up_after_20s());
    } catch (const std::runtime_error& e) {
        FAIL(std::string(e.what()));
    }
    CHECK(status == 128 + 9); // SIGKILL
    CHECK(child.stalled());
    CHECK(child.out().find("frame=1\n") != std::string::npos); // it did print
}

TEST_CASE("VideoExport: an ffmpeg printing for ever after its input ended fails the export, "
          "nothing left") {
    const std::string dir = fresh_dir("video_prints_for_ever");
    const std::string bin = fresh_dir("video_prints_for_ever_bin");
    write_text(bin + "/ffmpeg", std::string("#!/bin/sh\n") + kPrintsForEver + "\n");
    ::chmod((bin + "/ffmpeg").c_str(), 0755);
    std::string what;
    try {
        knot::cli::VideoExport mp4(
            bin + "/ffmpeg", dir + "/v.mp4", "YUV4MPEG2 W320 H200\n", 1, [] {}, 300);
        mp4.send_sound(std::vector<std::uint8_t>(100, 0)); // fits the pipe: it need not read it
        mp4.write_frame(std::vector<std::uint8_t>(1000, 0), [] {});
        mp4.finish(give_up_after_20s());
    } catch (const std::runtime_error& e) {
        what = e.what();
    }
    CHECK(what == "ffmpeg failed: no progress for 300 ms (it took no input, or did not exit once "
                  "its input had ended); it was killed");
    CHECK(std::filesystem::is_empty(dir)); // no v.mp4, no temporary
}
