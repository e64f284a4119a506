// knot's bench torus in OpenGL ES: the very vertices, normals, uvs, texture,
// camera and per-frame pose of engine/bench_scene.hpp, drawn by the GPU
// pipeline (here Mesa's llvmpipe) with a z-buffer, back faces culled.
#pragma once

#include "bench/llvmpipe/egl_offscreen.hpp"
#include "engine/bench_scene.hpp"

#include <vector>

namespace knot::llvmpipe {

struct GlTorus {
    TorusLook look = TorusLook::gouraud;
    GLuint program = 0, vertex_buffer = 0, index_buffer = 0, vertex_array = 0, texture = 0;
    GLsizei index_count = 0;
    GLint u_linear = -1, u_offset = -1, u_project = -1, u_to_light = -1;
};

// Uploads bench's mesh (seam vertices duplicated, so that a triangle
// across the seam takes the short way round as knot's rasterizer does) and
// its texture; compiles the look's shaders.
GlTorus upload_torus(const TorusBench& bench, TorusLook look);
void release_torus(GlTorus& t);

// Clears and draws the torus at `frame`, and waits for it (glFinish).
void draw_torus(const GlTorus& t, const TorusBench& bench, int frame);

// The finished frame as knot pixels (0x00RRGGBB), row 0 at the top.
std::vector<Pixel> read_frame(const Offscreen& o);

} // namespace knot::llvmpipe
