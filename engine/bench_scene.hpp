// The standard rasterizer benchmark scene of `knot bench`: a 96x24 torus
// (4608 triangles) four units away, 45 degree vertical field of view,
// Gouraud-lit, depth-buffered, turning 1.3 degrees a frame about x and 0.7
// about y. Its textured variants wrap a 256x256 texture four times around
// and once across (perspective-correct, nearest), or environment-map it.
#pragma once

#include "engine/framebuffer.hpp"
#include "engine/light.hpp"
#include "engine/mesh.hpp"
#include "engine/render.hpp"
#include "engine/transform.hpp"

namespace knot {

struct TorusBench {
    Mesh mesh;
    View view;
    Light light;
    Style style;
    Pixel background = 0;
};

enum class TorusLook : std::uint8_t {
    gouraud,  // lit, the orange torus
    textured, // an unlit 256x256 XOR texture, 4 x 1 repeats
    envmap,   // an unlit 256x256 chrome sphere map
};

TorusBench make_torus_bench(TorusLook look = TorusLook::gouraud);

// The object's rotation at a frame, rounded to the nearest binary angle.
ObjectTransform torus_bench_pose(int frame);

// Clears fb and draws the torus at `frame`.
void render_torus_bench(const TorusBench& bench, int frame, Framebuffer& fb);

} // namespace knot
