# effects: the demo's scenes, its running order and its default tracks.
file(GLOB KNOT_EFFECTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The default tracks and score are compiled in: demo.tracks and demo.score
# each become a raw string literal in a generated .cpp. Editing them re-runs
# the configure step (they are configure dependencies), and configure_file
# rewrites a .cpp only when its text changes. The literal's delimiter must not
# occur in the file.
function(knot_embed_text source variable delimiter template)
  set(path ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} text)
  string(FIND "${text}" ")${delimiter}\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "effects/${source} contains the raw string delimiter )${delimiter}\"")
  endif()
  set(${variable} "${text}")
  configure_file(${template}.in ${CMAKE_CURRENT_BINARY_DIR}/${template} @ONLY)
endfunction()
knot_embed_text(demo.tracks KNOT_DEMO_TRACKS knot_tracks demo_tracks.cpp)
knot_embed_text(demo.score KNOT_DEMO_SCORE knot_score demo_score.cpp)

add_library(knot_effects STATIC ${KNOT_EFFECTS_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/demo_tracks.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/demo_score.cpp)
target_include_directories(knot_effects PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_effects PUBLIC knot_engine knot_splines PRIVATE knot_warnings)
