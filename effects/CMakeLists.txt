# effects: the demo's scenes, its running order and its default tracks.
file(GLOB KNOT_EFFECTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The default tracks are compiled in: demo.tracks becomes a raw string literal
# in a generated .cpp. Editing demo.tracks re-runs the configure step (it is a
# configure dependency), and configure_file rewrites the .cpp only when its
# text changes. The literal's delimiter must not occur in the file.
set(KNOT_DEMO_TRACKS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/demo.tracks)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${KNOT_DEMO_TRACKS_FILE})
file(READ ${KNOT_DEMO_TRACKS_FILE} KNOT_DEMO_TRACKS)
string(FIND "${KNOT_DEMO_TRACKS}" ")knot_tracks\"" KNOT_DEMO_TRACKS_CLASH)
if(NOT KNOT_DEMO_TRACKS_CLASH EQUAL -1)
  message(FATAL_ERROR "effects/demo.tracks contains the raw string delimiter )knot_tracks\"")
endif()
configure_file(demo_tracks.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_tracks.cpp @ONLY)

add_library(knot_effects STATIC ${KNOT_EFFECTS_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/demo_tracks.cpp)
target_include_directories(knot_effects PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_effects PUBLIC knot_engine knot_splines PRIVATE knot_warnings)
