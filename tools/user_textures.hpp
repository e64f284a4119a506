// --texture NAME=FILE.png on knot play and knot render: the demo's texture
// slots replaced by the user's PNGs, all loaded before the first frame.
#pragma once

#include "effects/demo.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace knot::cli {

// Adds the repeatable --texture option (its help lists the slots) to `sub`.
void add_texture_option(CLI::App* sub, std::vector<std::string>& specs);

// Loads every NAME=FILE of --texture. UsageError (exit 2) for a value
// without '=', an empty NAME or FILE, a NAME that is no slot or given
// twice; std::runtime_error (exit 1), one line naming the file, for a file
// that cannot be read, is not a PNG or is not square with a power-of-two side.
UserTextures load_user_textures(const std::vector<std::string>& specs);

// The FILE of each NAME=FILE (a value without '=' as it is), for the checks
// that come before loading (tools/output_clash.hpp).
std::vector<std::string> user_texture_files(const std::vector<std::string>& specs);

} // namespace knot::cli
