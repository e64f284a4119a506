// Outputs that are inputs or each other (see output_clash.hpp).
#include "tools/output_clash.hpp"
#include "splines/shown_path.hpp"

#include "engine/atomic_file.hpp"
#include "tools/commands.hpp"

#include <filesystem>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

namespace knot::cli {

namespace {

std::string label(const NamedPath& p) {
    return p.flag.empty() ? shown_path(p.path) : p.flag + " " + shown_path(p.path);
}

} // namespace

namespace {

// What a name stands for now: "-" is whatever stdout is (a file the shell
// opened, a pipe), anything else what stat() finds.
bool identity(const std::string& path, struct stat& st) {
    return path == "-" ? ::fstat(STDOUT_FILENO, &st) == 0 : ::stat(path.c_str(), &st) == 0;
}

// The name a path will be created under: a symlink to nothing yet names the
// file at the end of its chain, as OutputFile creates it.
std::string created_name(const std::string& path) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
    try {
        return dangling_target(path);
    } catch (const std::runtime_error&) {
        return path; // a loop: the write itself will say so
    }
}

} // namespace

bool same_file(const std::string& a, const std::string& b) {
    if (a == "-" && b == "-") return true;
    struct stat sa {
    }, sb{};
    const bool has_a = identity(a, sa), has_b = identity(b, sb);
    // One file, pipe or socket by two names (a hard link, a symlink,
    // /dev/stdout beside "-"); a terminal or /dev/null takes both.
    if (has_a && has_b)
        return !S_ISCHR(sa.st_mode) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (has_a != has_b || a == "-" || b == "-") return false;
    // Neither exists yet: two outputs to be created under the same name.
    namespace fs = std::filesystem;
    std::error_code ea, eb;
    const fs::path pa = fs::weakly_canonical(fs::absolute(created_name(a), ea), ea);
    const fs::path pb = fs::weakly_canonical(fs::absolute(created_name(b), eb), eb);
    return !ea && !eb && pa == pb;
}

void refuse_output_clashes(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const NamedPath& out = outputs[i];
        if (out.path.empty()) continue;
        for (const NamedPath& in : inputs)
            // An input named "-" is a file of that name (knot reads no stdin).
            if (!in.path.empty() && same_file(out.path, in.path == "-" ? "./-" : in.path))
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
