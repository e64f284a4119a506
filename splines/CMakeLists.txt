# splines: fixed-point numbers, cubic segments, tracks, the track-file format.
# Standard library only.
file(GLOB KNOT_SPLINES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(knot_splines STATIC ${KNOT_SPLINES_SOURCES})
target_include_directories(knot_splines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_splines PRIVATE knot_warnings)
