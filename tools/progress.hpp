// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace knot::cli {

// "[#####     ]   5/10 frames  50%" (bar_width cells), plus "  123 fps" when fps >= 0;
// `unit` names what is counted ("frames", "frames of sound").
std::string progress_line(std::int64_t done, std::int64_t total, int bar_width, double fps = -1,
                          const std::string& unit = "frames");

bool stderr_is_terminal();

class Progress {
  public:
    // Draws nothing at all unless enabled.
    Progress(std::int64_t total, bool enabled, std::FILE* out = stderr,
             std::string unit = "frames");
    // Redraws the line (at most about 20 times a second, and always at the end).
    void update(std::int64_t done);
    // Ends the line with a newline if anything was drawn.
    void finish();

  private:
    std::int64_t total_;
    bool enabled_;
    std::FILE* out_;
    std::string unit_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
    std::chrono::steady_clock::time_point last_;
};

} // namespace knot::cli
