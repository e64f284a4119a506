# tests: one doctest executable per module, each registered with CTest.
# tests/<module>/*.cpp make knot_tests_<module>; main.cpp supplies doctest's
# main, compiled once for all of them (doctest's implementation is the
# slowest file of each test binary to compile).
add_library(knot_doctest_main OBJECT main.cpp)
target_link_libraries(knot_doctest_main PRIVATE doctest::doctest knot_warnings)

function(knot_module_tests module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(knot_tests_${module} $<TARGET_OBJECTS:knot_doctest_main> ${sources})
  target_link_libraries(knot_tests_${module} PRIVATE doctest::doctest knot_reference knot_warnings ${ARGN})
  target_compile_definitions(knot_tests_${module} PRIVATE
    KNOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    KNOT_BINARY="$<TARGET_FILE:knot>"
    KNOT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  add_dependencies(knot_tests_${module} knot)
  target_include_directories(knot_tests_${module} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  add_test(NAME ${module} COMMAND knot_tests_${module})
  set_tests_properties(${module} PROPERTIES LABELS ${module})
endfunction()

knot_module_tests(splines knot_splines)
knot_module_tests(engine knot_engine)
knot_module_tests(effects knot_effects knot_engine)
knot_module_tests(tools knot_splines knot_tools_core)
# Golden frames and audio: the demo rendered headless, compared bit for bit
# (knot_tools_core for the --music decoders, built for `knot` in any case).
knot_module_tests(golden knot_effects knot_engine knot_tools_core)
target_compile_definitions(knot_tests_golden PRIVATE
  KNOT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  KNOT_GOLDEN_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_failures")

# libFuzzer targets (clang only): the track-file parser and track building,
# and the score parser and synth; the sources are compiled into them so they
# carry the fuzzer's coverage.
if(KNOT_FUZZ)
  file(GLOB fuzz_splines CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/splines/*.cpp)
  add_executable(knot_fuzz_tracks ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_track_file.cpp ${fuzz_splines})
  target_include_directories(knot_fuzz_tracks PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(knot_fuzz_tracks PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -g -O1)
  target_link_options(knot_fuzz_tracks PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(knot_fuzz_tracks PRIVATE knot_warnings)

  # The score parser, song layout and renderer (the engine's synth files and
  # the splines they sample tracks through).
  file(GLOB fuzz_synth CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/synth*.cpp ${PROJECT_SOURCE_DIR}/engine/score.cpp)
  add_executable(knot_fuzz_score ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_score.cpp ${fuzz_synth} ${fuzz_splines})
  target_include_directories(knot_fuzz_score PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(knot_fuzz_score PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -g -O1)
  target_link_options(knot_fuzz_score PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(knot_fuzz_score PRIVATE knot_warnings)

  # The Rocket readers: .track files (splines) and .rocket XML (tools, expat).
  add_executable(knot_fuzz_rocket_track ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_rocket_track.cpp ${fuzz_splines})
  add_executable(knot_fuzz_rocket_xml ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_rocket_xml.cpp ${fuzz_splines}
                 ${PROJECT_SOURCE_DIR}/tools/rocket_xml.cpp)
  target_link_libraries(knot_fuzz_rocket_xml PRIVATE EXPAT::EXPAT)
  foreach(target knot_fuzz_rocket_track knot_fuzz_rocket_xml)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined
                           -fno-sanitize-recover=all -g -O1)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target} PRIVATE knot_warnings)
  endforeach()

  # The --music decoders: knot_fuzz_wav the WAV loader (SDL2) and knot's
  # conversion, knot_fuzz_music all of decode_music (WAV, Ogg Vorbis through
  # knot's page check and stb_vorbis, modules through libxmp). stb_vorbis is
  # compiled in, so the fuzzer follows its coverage too; SDL2 and libxmp are
  # Debian's libraries, not instrumented.
  set(fuzz_music_sources ${PROJECT_SOURCE_DIR}/tools/music_file.cpp ${PROJECT_SOURCE_DIR}/tools/input_file.cpp
      ${PROJECT_SOURCE_DIR}/tools/progress.cpp ${PROJECT_SOURCE_DIR}/tools/pcm.cpp ${PROJECT_SOURCE_DIR}/tools/decode_wav.cpp
      ${PROJECT_SOURCE_DIR}/tools/decode_ogg.cpp ${PROJECT_SOURCE_DIR}/tools/decode_module.cpp
      ${PROJECT_SOURCE_DIR}/tools/module_layout.cpp ${PROJECT_SOURCE_DIR}/tools/stb_vorbis.cpp ${PROJECT_SOURCE_DIR}/splines/shown_path.cpp)
  # The per-file settings tools/CMakeLists.txt gives these files (stb_vorbis's
  # silenced warnings, decode_wav's KNOT_HAVE_SDL_WAV), here too.
  foreach(source IN LISTS fuzz_music_sources)
    foreach(property COMPILE_OPTIONS COMPILE_DEFINITIONS)
      get_source_file_property(value ${source} DIRECTORY ${PROJECT_SOURCE_DIR}/tools ${property})
      if(value)
        set_source_files_properties(${source} PROPERTIES ${property} "${value}")
      endif()
    endforeach()
  endforeach()
  # Compiled once for both fuzzers.
  add_library(knot_fuzz_music_core OBJECT ${fuzz_music_sources})
  add_executable(knot_fuzz_wav ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_wav.cpp $<TARGET_OBJECTS:knot_fuzz_music_core>)
  add_executable(knot_fuzz_music ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_music.cpp $<TARGET_OBJECTS:knot_fuzz_music_core>)
  foreach(target knot_fuzz_music_core knot_fuzz_wav knot_fuzz_music)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_include_directories(${target} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined
                           -fno-sanitize-recover=all -g -O1)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target} PRIVATE knot_warnings PkgConfig::XMP)
    if(SDL2_FOUND)
      target_link_libraries(${target} PRIVATE SDL2::SDL2)
    endif()
  endforeach()
endif()
