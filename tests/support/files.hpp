// File and process helpers for the tests: a fresh folder, read a file, run the knot binary.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace knot::test {

// The tests' output folder. CTest gives each of its entries its own
// (KNOT_TEST_OUTPUT in the environment, tests/CMakeLists.txt), so entries run
// in parallel (ctest -j, a module split into several entries) never share a
// file; a test binary run by hand writes into KNOT_TEST_OUTPUT_DIR.
inline const std::string& output_dir() {
    static const std::string dir = [] {
        const char* env = std::getenv("KNOT_TEST_OUTPUT");
        return std::string(env && *env ? env : KNOT_TEST_OUTPUT_DIR);
    }();
    return dir;
}

// A fresh (empty) folder under the tests' output folder.
inline std::string fresh_dir(const std::string& name) {
    const std::string dir = output_dir() + "/" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Running knot: only in the test modules that build it first (KNOT_BINARY,
// tests/CMakeLists.txt: RUNS_KNOT), so the others never wait for its build.
#ifdef KNOT_BINARY
struct RunResult {
    int status = -1; // the exit status, or -1 when killed by a signal
    std::string out; // stdout
    std::string err; // stderr
};

// Runs `PREFIX knot ARGS` through the shell (ARGS already quoted), capturing
// both streams; PREFIX is e.g. "env -u DISPLAY".
inline RunResult run_knot_env(const std::string& prefix, const std::string& args,
                              const std::string& tag) {
    const std::string base = output_dir() + "/" + tag;
    std::filesystem::create_directories(output_dir());
    const std::string cmd = prefix + " '" + KNOT_BINARY + "' " + args + " >'" + base + ".out' 2>'" +
                            base + ".err' </dev/null";
    const int raw = std::system(cmd.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(base + ".out");
    r.err = read_file(base + ".err");
    return r;
}

// Runs `knot ARGS` through the shell (ARGS already quoted), capturing both streams.
inline RunResult run_knot(const std::string& args, const std::string& tag = "run") {
    return run_knot_env("", args, tag);
}
#endif

} // namespace knot::test
