// Drawing a mesh: object and camera transform, lighting, clipping and
// rasterization, depth-buffered or painter's sorted, flat or Gouraud.
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/light.hpp"
#include "engine/mesh.hpp"
#include "engine/transform.hpp"

#include <cstdint>

namespace knot {

enum class Shading : std::uint8_t { flat, gouraud };
enum class Visibility : std::uint8_t {
    depth_buffer,
    // Triangles sorted far to near by their vertices' summed depth (stable,
    // integer keys) and drawn without reading or writing the depth buffer.
    painter,
};

struct Style {
    Pixel color = rgb(255, 255, 255);
    Shading shading = Shading::gouraud;
    Visibility visibility = Visibility::depth_buffer;
    bool cull_back = true;
    std::int32_t fade = 256; // Q8 brightness, for fades between scenes
};

// Draws into the first view.viewport.height rows of fb.
void draw_mesh(Framebuffer& fb, const View& view, const Mesh& mesh, const ObjectTransform& object,
               const Light& light, const Style& style);

} // namespace knot
