// Drawing a mesh: object and camera transform, lighting, clipping and
// rasterization, depth-buffered or painter's sorted, flat or Gouraud, with
// optional depth cueing and an optional texture (mapped by the mesh's uvs or
// by the view-space normals, as an environment map).
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/light.hpp"
#include "engine/mesh.hpp"
#include "engine/texture.hpp"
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
    if (z >= fog.far_q12) return kFactorOne;
    const std::int64_t span = std::int64_t{fog.far_q12} - fog.near_q12;
    return static_cast<std::int32_t>(((std::int64_t{z} - fog.near_q12) * kFactorOne + span / 2) /
                                     span);
}
static_assert(fog_weight({4096, 8192, 0}, 4096) == 0);
static_assert(fog_weight({4096, 8192, 0}, 6144) == 128);
static_assert(fog_weight({4096, 8192, 0}, 8192) == 256);
static_assert(fog_weight({4096, 8192, 0}, 1 << 30) == 256);
static_assert(fog_weight({4096, 4096, 0}, 4097) == 256);

enum class Mapping : std::uint8_t {
    uv,          // the mesh's texture coordinates, times repeat_u and repeat_v
    environment, // a sphere map: (u, v) from the view-space normal, centre facing the viewer
};

// A texture on a mesh. With Shading::gouraud the texels are modulated by the
// light ("shademap"); with Shading::flat they are drawn as they are (unlit).
struct TextureMap {
    const Texture* texture = nullptr; // must outlive the draw
    Mapping mapping = Mapping::uv;
    bool perspective = true; // false: affine, the cheaper and wobblier 90s way
    std::int32_t repeat_u = 1, repeat_v = 1;
};

struct Style {
    Pixel color = rgb(255, 255, 255);
    Shading shading = Shading::gouraud;
    Visibility visibility = Visibility::depth_buffer;
    bool cull_back = true;
    std::int32_t fade = kFactorOne;    // Q8 brightness, for fades between scenes
    std::optional<Fog> fog;            // none: no depth cueing; the fog colour is faded too
    std::optional<TextureMap> texture; // replaces `color`; faded like it
};

// The Q8 texture coordinates (u, v) in texels of a size x size environment
// map for a Q14 view-space normal: the map's centre for a normal straight
// back at the viewer (0, 0, -1), its rim for normals across the view.
struct EnvCoord {
    std::int32_t u = 0, v = 0;
};
constexpr EnvCoord environment_uv(Vec3 normal, int size) {
    const std::int64_t centre = std::int64_t{size} << 7, reach = centre - 128; // half a texel in
    return {static_cast<std::int32_t>(centre + ((normal.x * reach) >> kUnitShift)),
            static_cast<std::int32_t>(centre - ((normal.y * reach) >> kUnitShift))};
}
static_assert(environment_uv({0, 0, -kUnit}, 256).u == 128 * 256);
static_assert(environment_uv({kUnit, 0, 0}, 256).u == 255 * 256 + 128);
static_assert(environment_uv({0, kUnit, 0}, 256).v == 128);

// Draws into the first view.viewport.height rows of fb.
void draw_mesh(Framebuffer& fb, const View& view, const Mesh& mesh, const ObjectTransform& object,
               const Light& light, const Style& style);

} // namespace knot
