// Extruded 3D letters built from the 8x8 font, so a title can be spelled in 3D.
#pragma once

#include "engine/mesh.hpp"

#include <cstdint>
#include <string_view>

namespace knot {

// Every set font pixel becomes a block `pixel` wide and high and `depth`
// deep (both Q12); only faces toward empty cells are built. The text is
// centred on the origin, reads along +x with y up, and its front faces
// look toward -z (toward the default camera). '\n' starts a new line.
Mesh make_text_mesh(std::string_view text, std::int32_t pixel, std::int32_t depth);

} // namespace knot
