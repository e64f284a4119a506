// EGL set-up for the llvmpipe reference: no display server, no window.
#include "bench/llvmpipe/egl_offscreen.hpp"

#include <EGL/eglext.h>

#include <stdexcept>

namespace knot::llvmpipe {

namespace {

void check(bool ok, const char* what) {
    if (!ok) throw std::runtime_error(std::string("llvmpipe bench: ") + what + " failed");
}

} // namespace

Offscreen open_offscreen(int width, int height) {
    Offscreen o;
    o.width = width;
    o.height = height;
    // The surfaceless platform needs no X or Wayland server (EGL 1.5 entry point).
    o.display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    check(o.display != EGL_NO_DISPLAY, "eglGetPlatformDisplay(surfaceless)");
    EGLint major = 0, minor = 0;
    check(eglInitialize(o.display, &major, &minor) == EGL_TRUE, "eglInitialize");
    check(eglBindAPI(EGL_OPENGL_ES_API) == EGL_TRUE, "eglBindAPI(OpenGL ES)");
    const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    check(eglChooseConfig(o.display, config_attribs, &config, 1, &count) == EGL_TRUE && count == 1,
          "eglChooseConfig(OpenGL ES 3)");
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE};
    o.context = eglCreateContext(o.display, config, EGL_NO_CONTEXT, context_attribs);
    check(o.context != EGL_NO_CONTEXT, "eglCreateContext(OpenGL ES 3)");
    check(eglMakeCurrent(o.display, EGL_NO_SURFACE, EGL_NO_SURFACE, o.context) == EGL_TRUE,
          "eglMakeCurrent without a surface");

    glGenFramebuffers(1, &o.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, o.fbo);
    glGenRenderbuffers(1, &o.color);
    glBindRenderbuffer(GL_RENDERBUFFER, o.color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, o.color);
    glGenRenderbuffers(1, &o.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, o.depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, o.depth);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE,
          "the framebuffer object");
    glViewport(0, 0, width, height);
    return o;
}

void close_offscreen(Offscreen& o) {
    if (o.display == EGL_NO_DISPLAY) return;
    glDeleteRenderbuffers(1, &o.depth);
    glDeleteRenderbuffers(1, &o.color);
    glDeleteFramebuffers(1, &o.fbo);
    eglMakeCurrent(o.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(o.display, o.context);
    eglTerminate(o.display);
    o = {};
}

std::string renderer_name() {
    const GLubyte* r = glGetString(GL_RENDERER);
    return r ? reinterpret_cast<const char*>(r) : "";
}

} // namespace knot::llvmpipe
