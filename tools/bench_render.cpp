// Whole-demo render speed and memory: runs `knot render` itself as a child
// process (the very command a user runs, started by tools/child_process.hpp),
// timing it and reading its peak resident set. Its frames go to a folder of
// its own under $TMPDIR (or /tmp), removed afterwards, a signal included.
#include "tools/bench.hpp"
#include "tools/child_process.hpp"
#include "tools/interrupt.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace knot::bench {

RenderRun bench_render_run(int jobs, int last_frame) {
    // Watched before the folder exists, so no signal leaves it behind.
    cli::InterruptGuard interrupt;
    std::string dir;
    try {
        dir = (std::filesystem::temp_directory_path() / "knot-bench-XXXXXX").string();
    } catch (const std::exception&) {
        dir = "/tmp/knot-bench-XXXXXX";
    }
    if (mkdtemp(dir.data()) == nullptr)
        throw std::runtime_error("bench: cannot create a temporary folder in " +
                                 std::filesystem::path(dir).parent_path().string() + " (" +
                                 std::strerror(errno) + ")");
    const std::vector<std::string> args = {"knot",   "render",
                                           "--out",  dir,
                                           "--jobs", std::to_string(jobs),
                                           "--to",   std::to_string(last_frame)};
    const auto start = std::chrono::steady_clock::now();
    int status = 1;
    long peak_kb = 0;
    std::string why; // the child's last line on stderr: its error
    try {
        // Its stdout and stderr are read into memory, so no progress bar is drawn.
        cli::ChildProcess knot("/proc/self/exe", args, 0);
        status = knot.wait([&interrupt] { interrupt.check(); });
        peak_kb = knot.peak_rss_kb();
        why = knot.err();
        interrupt.check(); // the child may have died of the same Ctrl-C first
    } catch (const cli::Interrupted&) {
        std::filesystem::remove_all(dir); // the child was killed, if it still ran
        throw;
    } catch (const std::exception&) {
        std::filesystem::remove_all(dir);
        throw std::runtime_error("bench: cannot start knot render");
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::filesystem::remove_all(dir);
    if (status != 0) {
        while (!why.empty() && (why.back() == '\n' || why.back() == '\r'))
            why.pop_back();
        why.erase(0, why.find_last_of('\n') + 1); // npos + 1: all of it
        if (why.rfind("knot: ", 0) == 0) why.erase(0, 6);
        throw std::runtime_error("bench: knot render failed" + (why.empty() ? "" : ": " + why));
    }
    RenderRun out;
    out.frames = last_frame + 1;
    out.seconds = seconds;
    out.fps = out.frames / seconds;
    out.peak_rss_mb = static_cast<double>(peak_kb) / 1024.0; // ru_maxrss is in KiB
    return out;
}

} // namespace knot::bench
