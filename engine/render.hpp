// Drawing a mesh: object and camera transform, lighting, clipping and
// rasterization, depth-buffered or painter's sorted, flat or Gouraud, with
// optional depth cueing.
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/light.hpp"
#include "engine/mesh.hpp"
#include "engine/transform.hpp"

#include <cstdint>
#include <optional>

namespace knot {

enum class Shading : std::uint8_t { flat, gouraud };
enum class Visibility : std::uint8_t {
    depth_buffer,
    // Triangles sorted far to near by their vertices' summed depth (stable,
    // integer keys) and drawn without reading or writing the depth buffer.
    painter,
};

// Depth cueing: a vertex's colour is mixed toward `color` by its camera-space
// depth z (Q12), not at all up to near_q12, linearly between, wholly from
// far_q12 on. The weight is per vertex and interpolated across the triangle
// like the Gouraud shade, so fog costs nothing per pixel when it is off.
struct Fog {
    std::int32_t near_q12 = 0;
    std::int32_t far_q12 = 0;
    Pixel color = 0;
};

// The Q8 fog weight 0..256 at camera depth z, rounded to nearest; with
// far <= near it steps from 0 to 256 just beyond near.
constexpr std::int32_t fog_weight(const Fog& fog, std::int32_t z) {
    if (z <= fog.near_q12) return 0;
    if (z >= fog.far_q12) return 256;
    const std::int64_t span = std::int64_t{fog.far_q12} - fog.near_q12;
    return static_cast<std::int32_t>(((std::int64_t{z} - fog.near_q12) * 256 + span / 2) / span);
}
static_assert(fog_weight({4096, 8192, 0}, 4096) == 0);
static_assert(fog_weight({4096, 8192, 0}, 6144) == 128);
static_assert(fog_weight({4096, 8192, 0}, 8192) == 256);
static_assert(fog_weight({4096, 8192, 0}, 1 << 30) == 256);
static_assert(fog_weight({4096, 4096, 0}, 4097) == 256);

struct Style {
    Pixel color = rgb(255, 255, 255);
    Shading shading = Shading::gouraud;
    Visibility visibility = Visibility::depth_buffer;
    bool cull_back = true;
    std::int32_t fade = 256; // Q8 brightness, for fades between scenes
    std::optional<Fog> fog;  // none: no depth cueing; the fog colour is faded too
};

// Draws into the first view.viewport.height rows of fb.
void draw_mesh(Framebuffer& fb, const View& view, const Mesh& mesh, const ObjectTransform& object,
               const Light& light, const Style& style);

} // namespace knot
