// Outputs that are inputs or each other (see output_clash.hpp).
#include "tools/output_clash.hpp"
#include "splines/shown_path.hpp"

#include "tools/commands.hpp"

#include <filesystem>
#include <system_error>

#include <sys/stat.h>

namespace knot::cli {

namespace {

std::string label(const NamedPath& p) {
    return p.flag.empty() ? shown_path(p.path) : p.flag + " " + shown_path(p.path);
}

} // namespace

bool same_file(const std::string& a, const std::string& b) {
    if (a == "-" || b == "-") return a == b;
    struct stat sa {
    }, sb{};
    const bool has_a = ::stat(a.c_str(), &sa) == 0, has_b = ::stat(b.c_str(), &sb) == 0;
    if (has_a && has_b)
        return S_ISREG(sa.st_mode) && S_ISREG(sb.st_mode) && sa.st_dev == sb.st_dev &&
               sa.st_ino == sb.st_ino;
    if (has_a != has_b) return false; // one exists, the other does not
    // Neither exists yet: two outputs to be created under the same name.
    namespace fs = std::filesystem;
    std::error_code ea, eb;
    const fs::path pa = fs::weakly_canonical(fs::absolute(a, ea), ea);
    const fs::path pb = fs::weakly_canonical(fs::absolute(b, eb), eb);
    return !ea && !eb && pa == pb;
}

void refuse_output_clashes(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const NamedPath& out = outputs[i];
        if (out.path.empty()) continue;
        for (const NamedPath& in : inputs)
            if (!in.path.empty() && same_file(out.path, in.path))
                throw UsageError(label(out) + " is the input " + label(in) +
                                 ": knot never writes over its inputs");
        for (std::size_t j = 0; j < i; ++j) {
            const NamedPath& other = outputs[j];
            if (other.path.empty() || !same_file(out.path, other.path)) continue;
            if (out.path == "-")
                throw UsageError(label(other) + " and " + label(out) +
                                 " cannot both write to stdout");
            throw UsageError(label(other) + " and " + label(out) +
                             " are the same file: each output needs its own");
        }
    }
}

} // namespace knot::cli
