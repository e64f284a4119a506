# effects: the demo's scenes, its running order and its default tracks.
file(GLOB KNOT_EFFECTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT KNOT_EFFECTS_SOURCES OR NOT TARGET knot_engine)
  return()
endif()
add_library(knot_effects STATIC ${KNOT_EFFECTS_SOURCES})
target_include_directories(knot_effects PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_effects PUBLIC knot_engine knot_splines PRIVATE knot_warnings)
