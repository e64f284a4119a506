// Clipping of a camera-space triangle against the near plane and the guard
// band, for triangles whose vertices are not all inside.
#pragma once

#include "engine/transform.hpp"

#include <array>
#include <cstdint>

namespace knot {

// The values a cut interpolates along with the position, all alike: those
// linear in camera space (depth and fog are recomputed from the new corner).
enum ClipValue : int {
    clip_shade, // Gouraud intensity
    clip_u,     // texture coordinates
    clip_v,
    kClipValues
};

struct ClipVertex {
    Vec3 p; // camera space, Q12
    std::array<std::int32_t, kClipValues> value{};
};

// A convex polygon: a triangle cut by up to five planes has at most 8 corners.
struct ClipPolygon {
    std::array<ClipVertex, 3 + kClipPlanes> v{};
    int count = 0;
};

// Cuts the triangle by every plane in `planes` (ClipBit mask). The result
// lies inside them, in the triangle's winding; fewer than 3 corners if nothing is left.
ClipPolygon clip_triangle(const View& view, const ClipVertex& a, const ClipVertex& b,
                          const ClipVertex& c, std::uint8_t planes);

} // namespace knot
