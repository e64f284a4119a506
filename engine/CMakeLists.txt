# engine: framebuffer, rasterizer, meshes, transforms, PNG output. Never SDL.
file(GLOB KNOT_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knot_engine STATIC ${KNOT_ENGINE_SOURCES})
target_include_directories(knot_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(knot_engine SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(knot_engine PUBLIC knot_splines ZLIB::ZLIB PRIVATE knot_warnings)
