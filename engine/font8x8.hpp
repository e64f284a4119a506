// The 8x8 bitmap font shared by 2D text and the extruded 3D letters.
#pragma once

#include <array>
#include <cstdint>

namespace knot {

inline constexpr int kGlyphSize = 8;

// Eight rows, top first; bit 7 is the leftmost pixel. Printable ASCII has a
// glyph each, lower case included; anything else draws as '?'.
using Glyph = std::array<std::uint8_t, kGlyphSize>;
Glyph glyph(char c);

} // namespace knot
