# tools: the `knot` command. The SDL2 player is the only code that includes SDL.
add_library(knot_reference INTERFACE)
target_include_directories(knot_reference INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_reference INTERFACE glm::glm)

# The pieces of the command that need no demo (unit-tested on their own):
# the y4m writer, the progress bar, the ordered job queue and the plot canvas.
set(KNOT_TOOLS_CORE_SOURCES y4m.cpp progress.cpp frame_pipeline.cpp plot_canvas.cpp)
list(TRANSFORM KNOT_TOOLS_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(knot_tools_core STATIC ${KNOT_TOOLS_CORE_SOURCES})
target_include_directories(knot_tools_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(knot_tools_core SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_link_libraries(knot_tools_core PUBLIC knot_splines Threads::Threads PRIVATE knot_warnings)

# The commands that run the demo (render, play, plot, tracks) need effects/
# and engine/; until those libraries exist they are left out of the build.
set(KNOT_DEMO_TOOL_SOURCES cmd_render.cpp cmd_tracks.cpp cmd_plot.cpp cmd_play.cpp track_source.cpp)
list(TRANSFORM KNOT_DEMO_TOOL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

file(GLOB KNOT_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM KNOT_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/player_sdl.cpp ${KNOT_TOOLS_CORE_SOURCES}
     ${KNOT_DEMO_TOOL_SOURCES})
add_executable(knot ${KNOT_TOOL_SOURCES})
target_link_libraries(knot PRIVATE knot_tools_core knot_splines knot_reference CLI11::CLI11 Threads::Threads knot_warnings)
foreach(lib knot_engine knot_effects)
  if(TARGET ${lib})
    target_link_libraries(knot PRIVATE ${lib})
  endif()
endforeach()
# The demo is there once effects/ defines what effects/demo.hpp declares.
set(KNOT_DEMO_DEFINED OFF)
if(TARGET knot_effects)
  file(GLOB knot_effects_sources ${PROJECT_SOURCE_DIR}/effects/*.cpp)
  foreach(src ${knot_effects_sources})
    file(STRINGS ${src} knot_make_demo REGEX "^DemoPtr make_demo\\(")
    if(knot_make_demo)
      set(KNOT_DEMO_DEFINED ON)
    endif()
  endforeach()
  if(NOT KNOT_DEMO_DEFINED)
    # Configure again when an effects source changes: it may define the demo then.
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${knot_effects_sources})
  endif()
endif()
if(KNOT_DEMO_DEFINED)
  target_sources(knot PRIVATE ${KNOT_DEMO_TOOL_SOURCES})
  target_compile_definitions(knot PRIVATE KNOT_HAVE_DEMO=1)
  # The tests of the demo commands link the demo to compare against it.
  target_link_libraries(knot_tools_core INTERFACE knot_effects knot_engine)
  target_compile_definitions(knot_tools_core INTERFACE KNOT_HAVE_DEMO=1)
  if(KNOT_BUILD_PLAYER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/player_sdl.cpp)
    target_sources(knot PRIVATE player_sdl.cpp)
    target_link_libraries(knot PRIVATE SDL2::SDL2)
    target_compile_definitions(knot PRIVATE KNOT_HAVE_PLAYER=1)
    target_compile_definitions(knot_tools_core INTERFACE KNOT_TOOLS_HAVE_PLAYER=1)
  endif()
endif()
set_target_properties(knot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
