// Refusing a command line whose outputs would write over one of its inputs
// or over each other (`--tracks my.tracks --wav my.tracks`, `--y4m a --video
// a`, `--y4m - --wav -`): a usage error (exit status 2) before anything is
// read or written, instead of a destroyed input or a lost output.
#pragma once

#include <string>
#include <vector>

namespace knot::cli {

// A file the command line names: the flag ("--wav"; "" for a positional
// argument) and its value. An empty value is not given and never clashes.
struct NamedPath {
    std::string flag;
    std::string path;
};

// True when a and b are one file: "-" is stdout, so it matches "-" and
// whatever stdout is (`--wav /dev/stdout`, or the file the shell redirected it
// to); existing files, FIFOs and sockets match by device and inode (hard
// links, symlinks, "./x" included); names not there yet by their absolute,
// normalised paths, symlinks in existing folders and links to nothing yet
// resolved. Character devices never match (two outputs to /dev/null or a
// terminal are fine).
bool same_file(const std::string& a, const std::string& b);

// Throws UsageError naming the first output that is one of the inputs or
// an earlier output.
void refuse_output_clashes(const std::vector<NamedPath>& inputs,
                           const std::vector<NamedPath>& outputs);

} // namespace knot::cli
