// An OpenGL ES 3 context with no window: EGL on Mesa's surfaceless platform,
// drawing into a framebuffer object (colour RGBA8 plus a 24-bit depth buffer).
#pragma once

#include <EGL/egl.h>
#include <GLES3/gl3.h>

#include <string>

namespace knot::llvmpipe {

struct Offscreen {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    GLuint fbo = 0, color = 0, depth = 0;
    int width = 0, height = 0;
};

// Makes the context current and binds a width x height framebuffer object.
// Throws std::runtime_error with one line saying which step failed.
Offscreen open_offscreen(int width, int height);
void close_offscreen(Offscreen& o);

// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
std::string renderer_name();

} // namespace knot::llvmpipe
