# tools: the `knot` command. The SDL2 player and the WAV loader are the only code
# that includes SDL.
add_library(knot_reference INTERFACE)
target_include_directories(knot_reference INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_reference INTERFACE glm::glm)

# The music files (--music): WAV through SDL2, Ogg Vorbis through stb_vorbis,
# modules through libxmp, each decoder one file (and the file reading and
# progress bar they use). A library of their own: the golden audio test and
# the --music fuzzers (tests/CMakeLists.txt, from its SOURCES) need only these.
set(KNOT_MUSIC_SOURCES music_file.cpp input_file.cpp progress.cpp pcm.cpp decode_wav.cpp decode_ogg.cpp
    decode_module.cpp module_layout.cpp stb_vorbis.cpp)
list(TRANSFORM KNOT_MUSIC_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(knot_music STATIC ${KNOT_MUSIC_SOURCES})
target_include_directories(knot_music PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(knot_music SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_link_libraries(knot_music PUBLIC knot_splines PkgConfig::XMP PRIVATE knot_warnings)
# stb_vorbis is Debian's code, not ours: its one file is built with its own
# warnings silenced (and without UBSan's checks, whose reports would be about
# it, not about knot); nothing else is relaxed.
set_source_files_properties(stb_vorbis.cpp PROPERTIES COMPILE_OPTIONS "-w;-fno-sanitize=undefined")
if(SDL2_FOUND)
  target_link_libraries(knot_music PUBLIC SDL2::SDL2)
  set_source_files_properties(decode_wav.cpp PROPERTIES COMPILE_DEFINITIONS KNOT_HAVE_SDL_WAV=1)
endif()

# The pieces of the command that need no SDL and no command line (unit-tested
# on their own): the y4m writer, the ordered job queue, the JSON writer, the
# CPU model name, the plot canvas, loading the tracks, the player's state and
# audio clock, and Rocket: the protocol codec, the client, live editing, the
# socket and .rocket files; the soundtrack (and the music files above); the
# child process and the ffmpeg export (--video) it runs; the signal handling.
set(KNOT_TOOLS_CORE_SOURCES interrupt.cpp y4m.cpp json_writer.cpp cpu_model.cpp frame_pipeline.cpp plot_canvas.cpp track_source.cpp
    player_state.cpp audio_clock.cpp rocket_protocol.cpp rocket_xml.cpp rocket_client.cpp
    rocket_live.cpp rocket_socket.cpp rocket_player.cpp soundtrack.cpp child_process.cpp video_export.cpp)
list(TRANSFORM KNOT_TOOLS_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(knot_tools_core STATIC ${KNOT_TOOLS_CORE_SOURCES})
target_include_directories(knot_tools_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(knot_tools_core PUBLIC knot_music knot_effects knot_engine knot_splines Threads::Threads
                      EXPAT::EXPAT PRIVATE knot_warnings)

file(GLOB KNOT_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM KNOT_TOOL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/player_sdl.cpp ${KNOT_MUSIC_SOURCES}
            ${KNOT_TOOLS_CORE_SOURCES})
add_executable(knot ${KNOT_TOOL_SOURCES})
target_link_libraries(knot PRIVATE knot_tools_core knot_effects knot_engine knot_splines knot_reference
                      CLI11::CLI11 Threads::Threads knot_warnings)
if(KNOT_BUILD_PLAYER)
  target_sources(knot PRIVATE player_sdl.cpp)
  target_link_libraries(knot PRIVATE SDL2::SDL2)
  target_compile_definitions(knot PRIVATE KNOT_HAVE_PLAYER=1)
endif()
target_compile_definitions(knot PRIVATE KNOT_VERSION="${PROJECT_VERSION}")
set_target_properties(knot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
