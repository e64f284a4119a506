// The triangle rasterizer: sub-pixel integer vertices, exact integer edge
// functions with the top-left fill rule, per-row spans, flat or Gouraud
// colour, optionally mixed toward a fog colour, with or without the depth
// buffer. Every per-vertex value is one plane of an array, interpolated
// the same way (llvmpipe's a0/dadx/dady).
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/texture.hpp"

#include <array>
#include <cstdint>

namespace knot {

// Vertices are snapped to 1/16 pixel; pixel (i, j) has its centre at
// (16 i + 8, 16 j + 8).
inline constexpr int kSubpixelBits = 4;
inline constexpr std::int32_t kSubpixel = 1 << kSubpixelBits;

// Vertex depth is 1/z-like (larger nearer), at most kMaxDepth; the depth
// buffer stores it with kDepthFracBits more bits, so a cleared 0 is farthest.
inline constexpr std::int32_t kMaxDepth = 1 << 24;
inline constexpr int kDepthFracBits = 6;

// Vertices beyond this many sub-pixel units from the origin are refused:
// callers clip to a guard band far inside it, and the setup's 64-bit
// products stay exact.
inline constexpr std::int32_t kMaxRasterCoord = 1 << 17;

// The values interpolated across a triangle, each a plane (value at the
// origin, steps per x and per y) set up, clamped and stepped by one code path.
enum RasterPlane : int {
    plane_depth, // 0..kMaxDepth, larger nearer
    plane_shade, // 0..255, Gouraud intensity indexing the ramp
    plane_fog,   // 0..256, Q8 weight of RasterStyle::fog_color (when fog is on)
    plane_u,     // texture coordinates in Q8 texels (RasterFill::texture, shademap)
    plane_v,
    kRasterPlanes
};

struct RasterVertex {
    std::int32_t x = 0, y = 0;                       // sub-pixel screen position
    std::array<std::int32_t, kRasterPlanes> value{}; // indexed by RasterPlane
};

enum class RasterFill : std::uint8_t {
    flat,     // every pixel is RasterStyle::flat_color
    gouraud,  // interpolated shade looks up RasterStyle::ramp
    texture,  // the texel at (u, v), nearest, wrapped
    shademap, // the texel modulated by the interpolated shade (255: the texel itself)
};

// Texture coordinates are interpolated perspective-correct (u/z, v/z and 1/z
// are the planes, divided every kPerspectiveSpan pixels with linear steps
// between) or affine (u and v themselves are the planes).
inline constexpr int kPerspectiveSpanLog2 = 4;
inline constexpr int kPerspectiveSpan = 1 << kPerspectiveSpanLog2;

struct RasterStyle {
    RasterFill fill = RasterFill::flat;
    bool depth_test = true; // false: painter's mode, depth neither read nor written
    bool cull_back = true;  // false: both windings are drawn
    Pixel flat_color = 0;
    const Pixel* ramp = nullptr; // 256 entries, for RasterFill::gouraud
    // Depth cueing: the flat or ramp colour is mixed toward fog_color by the
    // vertices' fog weights, interpolated like the shade (mix_q8 in light.hpp).
    // Its own instantiation of the span loop, so triangles without fog pay nothing.
    bool fog = false;
    Pixel fog_color = 0;
    // For RasterFill::texture and shademap. Each triangle's coordinates are
    // moved by whole repeats of the texture so they stay small; with
    // uv_periodic, each corner also takes the shortest way around from the
    // first (a mesh whose coordinates wrap at a seam, like a torus).
    const Texture* texture = nullptr;
    bool perspective = true;
    bool uv_periodic = false;
};

// A rectangle of pixels with a row stride, so tests can surround it with
// guard pixels; depth may be null when depth_test is false.
struct RasterTarget {
    Pixel* color = nullptr;
    std::int32_t* depth = nullptr;
    int width = kScreenW;
    int height = kScreenH;
    int stride = kScreenW;
};

RasterTarget raster_target(Framebuffer& fb, int height = kScreenH);

// Twice the signed screen area; positive for front faces, which run
// clockwise on the screen (y down). Exact for |coordinates| <= 2^30.
constexpr std::int64_t signed_area2(const RasterVertex& a, const RasterVertex& b,
                                    const RasterVertex& c) {
    return (std::int64_t{b.x} - a.x) * (std::int64_t{c.y} - a.y) -
           (std::int64_t{b.y} - a.y) * (std::int64_t{c.x} - a.x);
}

// Draws one triangle; returns false when nothing could be drawn (culled,
// degenerate or refused), true otherwise even if no pixel centre was covered.
bool raster_triangle(const RasterTarget& target, const RasterStyle& style, const RasterVertex& a,
                     const RasterVertex& b, const RasterVertex& c);

} // namespace knot
