// Reading a file the user names (a track file, a music file) whole into memory.
#pragma once

#include <string>

namespace knot::cli {

// The bytes of path; false with a one-phrase reason for a folder, a device, a
// kernel file (/proc, /sys: "not a KIND"), a file over max_bytes or a read error.
bool read_input_file(const std::string& path, long long max_bytes, const std::string& kind,
                     std::string& bytes, std::string& why);

} // namespace knot::cli
