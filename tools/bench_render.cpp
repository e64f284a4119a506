// Whole-demo render speed and memory: runs `knot render` itself as a child
// process (the very command a user runs), timing it and reading its peak
// resident set from wait4's rusage.
#include "tools/bench.hpp"

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <vector>

extern char** environ;

namespace knot::bench {

RenderRun bench_render_run(int jobs, int last_frame) {
    char pattern[] = "/tmp/knot-bench-XXXXXX";
    if (mkdtemp(pattern) == nullptr) throw std::runtime_error("bench: cannot create a temporary folder");
    const std::string dir = pattern;
    std::vector<std::string> args = {"knot",   "render", "--out", dir, "--jobs", std::to_string(jobs),
                                     "--to", std::to_string(last_frame)};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        std::filesystem::remove_all(dir);
        throw std::runtime_error("bench: cannot start knot render");
    }
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::filesystem::remove_all(dir);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("bench: knot render failed");
    RenderRun out;
    out.frames = last_frame + 1;
    out.seconds = seconds;
    out.fps = out.frames / seconds;
    out.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB
    return out;
}

} // namespace knot::bench
