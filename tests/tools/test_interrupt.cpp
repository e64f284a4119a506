// The signals that end knot by default: with remove_temporaries_on_stop_signals
// a signal that comes while an output is half written removes its temporary
// before knot dies of it, and a signal ignored at start stays ignored.
#include "engine/atomic_file.hpp"
#include "tests/support/files.hpp"
#include "tests/tools/tools_test_util.hpp"
#include "tools/interrupt.hpp"

#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// Forks a child that installs the handlers (after `ignore`, as a parent
// shell would), opens an output in dir, writes to it and sends itself sig;
// returns the child's wait status.
int child_signalled_mid_write(const std::string& dir, int sig, bool ignore) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (ignore) ::signal(sig, SIG_IGN);
        knot::cli::remove_temporaries_on_stop_signals();
        {
            knot::OutputFile out(dir + "/out.txt");
            out.write("half");
            ::raise(sig);
            if (ignore) out.commit();
        }
        ::_exit(7); // not killed: only right when the signal is ignored
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

} // namespace

TEST_CASE("a stop signal mid-write removes the temporary, then ends the process by it") {
    for (const int sig : knot::cli::stop_signals()) {
        CAPTURE(sig);
        const std::string dir = knot::test::fresh_dir("stop_signal_" + std::to_string(sig));
        const int status = child_signalled_mid_write(dir, sig, false);
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == sig);
        CHECK(fs::is_empty(dir)); // no .knot-PID-N.tmp left, and no out.txt
    }
}

TEST_CASE("a stop signal ignored at start stays ignored: the write goes on and commits") {
    const std::string dir = knot::test::fresh_dir("stop_signal_ignored");
    const int status = child_signalled_mid_write(dir, SIGHUP, true);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 7);
    CHECK(knot::test::read_file(dir + "/out.txt") == "half");
}

namespace {

// Forks a child that holds an output and an InterruptGuard, is sent SIGTERM
// (to the process, as kill does: the guard's watcher takes it), works on
// past it, and calls check() at the end or not; returns its wait status.
int child_with_late_signal(const std::string& dir, bool check_at_end) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        knot::cli::remove_temporaries_on_stop_signals();
        knot::OutputFile out(dir + "/out.txt");
        out.write("half");
        try {
            knot::cli::InterruptGuard guard;
            ::kill(::getpid(), SIGTERM);
            if (check_at_end) {
                // The watcher takes it within 20 ms; a loaded (sanitizer)
                // machine gets 10 s before the signal counts as lost.
                for (int i = 0; i < 1000; ++i) {
                    guard.check();
                    ::usleep(10 * 1000);
                }
            } else {
                ::usleep(300 * 1000); // taken by then, or delivered once the guard is gone
            }
        } catch (const knot::cli::Interrupted& stop) {
            ::_exit(stop.signal == SIGTERM ? 8 : 9); // reported once, as the command does
        }
        ::_exit(7); // the signal was lost
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

} // namespace

TEST_CASE("a signal the InterruptGuard took after the last check() still ends knot by it") {
    const std::string dir = knot::test::fresh_dir("guard_late_signal");
    const int late = child_with_late_signal(dir, false);
    CHECK(WIFSIGNALED(late));
    CHECK(WTERMSIG(late) == SIGTERM);
    CHECK(fs::is_empty(dir)); // the temporary removed by the handler
    // Reported by check(): the command's own exit, the signal not raised again.
    const int checked = child_with_late_signal(dir, true);
    REQUIRE(WIFEXITED(checked));
    CHECK(WEXITSTATUS(checked) == 8);
}

TEST_CASE("play: SIGTERM is SDL's quit event, so the player ends cleanly (status 0)") {
    if (knot::test::run_knot("--version", "version_signal").out.find("with the SDL2 player") ==
        std::string::npos)
        return; // no player in this build
    const std::string dir = knot::test::fresh_dir("play_sigterm");
    // The player says it has no audio device once it runs; then the signal.
    REQUIRE(knot::test::run_bash(
                "d='" + dir + "'\nSDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy '" +
                std::string(KNOT_BINARY) +
                "' play >/dev/null 2>\"$d/err\" &\np=$!\n"
                "i=0; until [ -s \"$d/err\" ] || [ $i -ge 2000 ]; do sleep 0.01; i=$((i+1)); done\n"
                "sleep 0.3\nkill -TERM $p\nwait $p; echo $? >\"$d/status\"\n") == 0);
    CHECK(knot::test::read_file(dir + "/status") == "0\n");
}
