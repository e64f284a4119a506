// Shared helpers of the demo command tests: fresh output directories, file
// checks and edits of the dumped track file.
#pragma once

#include "tests/support/files.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace knot::test {

inline void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

inline bool exists(const std::string& path) {
    return std::filesystem::exists(path);
}

// The shell line that starts a background program holding the shell's
// stdout and stderr for 30 s, the shell writing its PID to pid_file before
// going on: a program the shell's parent must kill (it would not end on its
// own for 30 s).
inline std::string lingering_program(const std::string& pid_file) {
    return "/bin/sleep 30 & echo $! >'" + pid_file + "';";
}

// Whether the program lingering_program(pid_file) started is gone within 10
// s (a zombie counts as gone): bounded by time, not by a guess of how fast
// the machine is.
inline bool lingering_program_gone(const std::string& pid_file) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    long pid = 0;
    if (!(std::ifstream(pid_file) >> pid) || pid <= 0) return false;
    while (std::chrono::steady_clock::now() < deadline) {
        if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return true;
        std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
        std::string field, name, state;
        if (stat >> field >> name >> state && state == "Z") return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

inline int line_count(const std::string& s) {
    int n = 0;
    for (char c : s)
        n += c == '\n';
    return n;
}

inline std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t nl = text.find('\n', start);
        if (nl == std::string::npos) nl = text.size();
        lines.push_back(text.substr(start, nl - start));
        start = nl + 1;
    }
    return lines;
}

inline std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) {
        out += l;
        out += '\n';
    }
    return out;
}

// 0-based index of the first line starting with prefix, or -1.
inline int find_line(const std::vector<std::string>& lines, const std::string& prefix) {
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (lines[i].rfind(prefix, 0) == 0) return static_cast<int>(i);
    return -1;
}

// Where track `name`'s lines are in a track file's lines: [first, end), its
// "track NAME ..." line and the key lines under it; throws when it is not there.
inline std::pair<std::size_t, std::size_t> track_lines(const std::vector<std::string>& lines,
                                                       const std::string& name) {
    const int start = find_line(lines, "track " + name + " ");
    if (start < 0) throw std::runtime_error("no track " + name + " in the file");
    std::size_t end = static_cast<std::size_t>(start) + 1;
    while (end < lines.size() && lines[end].rfind("  ", 0) == 0)
        ++end;
    return {static_cast<std::size_t>(start), end};
}

// The whitespace-separated words of a line.
inline std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        const std::size_t s = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (i > s) out.push_back(line.substr(s, i - s));
    }
    return out;
}

// Runs a bash script; returns its exit status. The script has
// `wait_for FILE`: up to 20 s until FILE exists.
inline int run_bash(const std::string& script) {
    const std::string path = knot::test::output_dir() + "/script.sh";
    write_text(path, "wait_for() { i=0; while [ ! -e \"$1\" ] && [ $i -lt 2000 ]; do sleep 0.01; "
                     "i=$((i+1)); done; }\n" +
                         script);
    const int raw = std::system(("bash '" + path + "'").c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// What knot render says when a signal stops it.
inline std::string interrupted_message(int sig) {
    return "knot render: interrupted (signal " + std::to_string(sig) +
           "); the frames written are whole\n";
}

// The built-in tracks, as `knot tracks dump` writes them.
inline std::string dumped_tracks() {
    static const std::string text = run_knot("tracks dump", "dump_for_tests").out;
    return text;
}

} // namespace knot::test
