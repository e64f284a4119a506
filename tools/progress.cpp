// The progress bar.
#include "tools/progress.hpp"

#include <utility>

#include <unistd.h>

namespace knot::cli {

std::string progress_line(std::int64_t done, std::int64_t total, int bar_width, double fps,
                          const std::string& unit) {
    const std::int64_t safe_total = total > 0 ? total : 1;
    const std::int64_t filled = done * bar_width / safe_total;
    std::string line = "[";
    for (int i = 0; i < bar_width; ++i)
        line += i < filled ? '#' : ' ';
    line += "] ";
    const std::string t = std::to_string(total);
    std::string d = std::to_string(done);
    if (d.size() < t.size()) d.insert(0, t.size() - d.size(), ' ');
    line += d + "/" + t + " " + unit + " ";
    std::string pct = std::to_string(done * 100 / safe_total);
    if (pct.size() < 3) pct.insert(0, 3 - pct.size(), ' ');
    line += pct + "%";
    if (fps >= 0) line += "  " + std::to_string(static_cast<long long>(fps + 0.5)) + " fps";
    return line;
}

bool stderr_is_terminal() {
    return ::isatty(STDERR_FILENO) == 1;
}

Progress::Progress(std::int64_t total, bool enabled, std::FILE* out, std::string unit)
    : total_(total), enabled_(enabled), out_(out), unit_(std::move(unit)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::int64_t done) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && done < total_ && now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    const double secs = std::chrono::duration<double>(now - start_).count();
    const double fps = secs > 0 ? static_cast<double>(done) / secs : 0;
    std::fprintf(out_, "\r%s", progress_line(done, total_, 40, fps, unit_).c_str());
    std::fflush(out_);
    drawn_ = true;
}

void Progress::finish() {
    if (!drawn_) return;
    std::fputc('\n', out_);
    std::fflush(out_);
    drawn_ = false;
}

} // namespace knot::cli
