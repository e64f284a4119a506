# The llvmpipe reference for `knot bench`'s tori (issue 11): Mesa's software
# OpenGL ES draws the same torus with the same texture. Built only with
# -DKNOT_LLVMPIPE_BENCH=ON (scripts/bench-llvmpipe does that), never by the
# default build or CI, which need no OpenGL.
find_path(KNOT_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
find_path(KNOT_GLES3_INCLUDE_DIR GLES3/gl3.h REQUIRED)
find_library(KNOT_EGL_LIBRARY EGL REQUIRED)
find_library(KNOT_GLES_LIBRARY GLESv2 REQUIRED)

add_executable(knot_llvmpipe_bench main.cpp egl_offscreen.cpp torus_gl.cpp)
target_include_directories(knot_llvmpipe_bench SYSTEM PRIVATE ${KNOT_EGL_INCLUDE_DIR} ${KNOT_GLES3_INCLUDE_DIR})
target_link_libraries(knot_llvmpipe_bench PRIVATE knot_engine ${KNOT_EGL_LIBRARY} ${KNOT_GLES_LIBRARY}
                      knot_warnings)
