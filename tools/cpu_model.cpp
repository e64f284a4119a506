// The processor's model name from /proc/cpuinfo (Linux); "unknown" elsewhere.
#include "tools/cpu_model.hpp"

#include <fstream>
#include <sstream>

namespace knot::cli {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

} // namespace

std::string cpu_model_from(std::string_view cpuinfo) {
    while (!cpuinfo.empty()) {
        const std::size_t end = cpuinfo.find('\n');
        const std::string_view line = cpuinfo.substr(0, end);
        cpuinfo = end == std::string_view::npos ? std::string_view{} : cpuinfo.substr(end + 1);
        const std::size_t colon = line.find(':');
        if (colon == std::string_view::npos || trim(line.substr(0, colon)) != "model name")
            continue;
        const std::string_view value = trim(line.substr(colon + 1));
        return value.empty() ? "unknown" : std::string(value);
    }
    return "unknown";
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    if (!in) return "unknown";
    std::ostringstream text;
    text << in.rdbuf();
    return cpu_model_from(text.str());
}

} // namespace knot::cli
