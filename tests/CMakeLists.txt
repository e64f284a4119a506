# tests: one doctest executable per module, each registered with CTest.
# tests/<module>/*.cpp make knot_tests_<module>; main.cpp supplies doctest's
# main, compiled once for all of them (doctest's implementation is the
# slowest file of each test binary to compile).
add_library(knot_doctest_main OBJECT main.cpp)
target_link_libraries(knot_doctest_main PRIVATE doctest::doctest knot_warnings)

# Release compiles the test code itself with -O1 instead of -O3: about a
# quarter less compile time (six of the largest test files: 31.7 CPU s at
# -O3, 23.1 at -O1) and the tests run as fast. What they test, knot's
# libraries and the knot command, keeps Release's -O3; the other builds
# (--opt, --sanitize) compile the tests as they compile everything.
set(knot_test_options $<$<CONFIG:Release>:-O1>)
target_compile_options(knot_doctest_main PRIVATE ${knot_test_options})

# One CTest entry: knot_tests_MODULE with doctest's arguments ARGN, labelled
# MODULE, writing into its own output folder (KNOT_TEST_OUTPUT, read by
# tests/support/files.hpp), so entries that ctest -j runs side by side never
# share a file.
function(knot_test_entry name module)
  add_test(NAME ${name} COMMAND knot_tests_${module} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS ${module}
    ENVIRONMENT KNOT_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/output/${name})
endfunction()

# knot_module_tests(MODULE [RUNS_KNOT] LIBRARY... [SPLIT FILES...]): the
# executable and its CTest entry. RUNS_KNOT: its tests run the knot command
# (KNOT_BINARY), so knot is built first; the others do not need knot (CI's
# golden steps build knot_tests_golden without it). With SPLIT the module's
# tests are several entries, so that ctest -j overlaps them: one for each
# FILES (doctest --source-file wildcards, comma-separated) and a last one,
# MODULE itself, for every file that none of them names (a new test file is
# never left out).
function(knot_module_tests module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "RUNS_KNOT" "" "SPLIT")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(knot_tests_${module} $<TARGET_OBJECTS:knot_doctest_main> ${sources})
  target_compile_options(knot_tests_${module} PRIVATE ${knot_test_options})
  target_link_libraries(knot_tests_${module} PRIVATE doctest::doctest knot_reference knot_warnings
                        ${arg_UNPARSED_ARGUMENTS})
  target_compile_definitions(knot_tests_${module} PRIVATE
    KNOT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    KNOT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  if(arg_RUNS_KNOT)
    target_compile_definitions(knot_tests_${module} PRIVATE KNOT_BINARY="$<TARGET_FILE:knot>")
    add_dependencies(knot_tests_${module} knot)
  endif()
  target_include_directories(knot_tests_${module} SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  # MODULE's entry (with SPLIT: every file that no part names), then the
  # parts. A split module is a long one: a high COST starts its entries before
  # the short modules' on a clean build, when CTest has no timings yet (it
  # starts equal COSTs in the order they are defined).
  string(REPLACE ";" "," named "${arg_SPLIT}")
  if(named)
    knot_test_entry(${module} ${module} --source-file-exclude=${named})
    set_tests_properties(${module} PROPERTIES COST 100)
  else()
    knot_test_entry(${module} ${module})
  endif()
  set(part 0)
  foreach(files IN LISTS arg_SPLIT)
    math(EXPR part "${part} + 1")
    knot_test_entry(${module}_${part} ${module} --source-file=${files})
    set_tests_properties(${module}_${part} PROPERTIES COST 100)
  endforeach()
endfunction()

knot_module_tests(splines knot_splines)
knot_module_tests(engine knot_engine)
# SPLIT, so ctest -j runs the long modules side by side: the tools tests
# (39 s in one entry in Release, 102 s under the sanitizers) as three entries
# of about equal time, effects' track extremes (most of its 25 s under the
# sanitizers) apart from the rest.
knot_module_tests(tools RUNS_KNOT knot_splines knot_tools_core SPLIT
  */test_cmd_outputs.cpp,*/test_cmd_music.cpp,*/test_render_interrupt.cpp,*/test_child_process.cpp
  */test_cmd_tracks.cpp,*/test_cmd_render_video.cpp,*/test_cmd_inputs.cpp)
knot_module_tests(effects knot_effects knot_engine SPLIT */test_track_extremes.cpp)
# Golden frames and audio: the demo rendered headless, compared bit for bit
# (knot_music for the --music decoders).
knot_module_tests(golden knot_effects knot_engine knot_music)
target_compile_definitions(knot_tests_golden PRIVATE
  KNOT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  KNOT_GOLDEN_FAILURES_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden_failures")

# libFuzzer targets (clang only): the track-file parser and track building,
# and the score parser and synth; the sources are compiled into them so they
# carry the fuzzer's coverage.
if(KNOT_FUZZ)
  # Every fuzzer's code is compiled once, with the fuzzers' flags: the splines
  # (all of them need those) and the music decoders are libraries of their own.
  set(fuzz_compile -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1)
  set(fuzz_link -fsanitize=fuzzer,address,undefined)
  file(GLOB fuzz_splines CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/splines/*.cpp)
  add_library(knot_fuzz_splines STATIC ${fuzz_splines})
  add_executable(knot_fuzz_tracks ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_track_file.cpp)

  # The score parser, song layout and renderer (the engine's synth files and
  # the splines they sample tracks through).
  file(GLOB fuzz_synth CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/synth*.cpp ${PROJECT_SOURCE_DIR}/engine/score.cpp)
  add_executable(knot_fuzz_score ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_score.cpp ${fuzz_synth})

  # The Rocket readers: .track files (splines) and .rocket XML (tools, expat).
  add_executable(knot_fuzz_rocket_track ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_rocket_track.cpp)
  add_executable(knot_fuzz_rocket_xml ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_rocket_xml.cpp
                 ${PROJECT_SOURCE_DIR}/tools/rocket_xml.cpp)
  target_link_libraries(knot_fuzz_rocket_xml PRIVATE EXPAT::EXPAT)
  # A Rocket editor's bytes after its greeting, into the client and the live tracks.
  add_executable(knot_fuzz_rocket_live ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_rocket_live.cpp
                 ${PROJECT_SOURCE_DIR}/tools/rocket_client.cpp
                 ${PROJECT_SOURCE_DIR}/tools/rocket_protocol.cpp
                 ${PROJECT_SOURCE_DIR}/tools/rocket_live.cpp
                 ${PROJECT_SOURCE_DIR}/engine/atomic_file.cpp)

  # The --music decoders: knot_fuzz_wav the WAV loader (SDL2) and knot's
  # conversion, knot_fuzz_music all of decode_music (WAV, Ogg Vorbis through
  # knot's page check and stb_vorbis, modules through libxmp). stb_vorbis is
  # compiled in, so the fuzzer follows its coverage too; SDL2 and libxmp are
  # Debian's libraries, not instrumented.
  get_target_property(fuzz_music_sources knot_music SOURCES)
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
  add_library(knot_fuzz_music_core STATIC ${fuzz_music_sources})
  target_include_directories(knot_fuzz_music_core SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_link_libraries(knot_fuzz_music_core PUBLIC PkgConfig::XMP)
  if(SDL2_FOUND)
    target_link_libraries(knot_fuzz_music_core PUBLIC SDL2::SDL2)
  endif()
  # A user texture PNG: knot's checks and stb_image, compiled in.
  add_executable(knot_fuzz_texture_png ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_texture_png.cpp
                 ${PROJECT_SOURCE_DIR}/engine/texture_png.cpp ${PROJECT_SOURCE_DIR}/engine/texture.cpp)
  target_include_directories(knot_fuzz_texture_png SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_link_libraries(knot_fuzz_texture_png PRIVATE ZLIB::ZLIB)
  add_executable(knot_fuzz_wav ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_wav.cpp)
  add_executable(knot_fuzz_music ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_music.cpp)
  foreach(target knot_fuzz_wav knot_fuzz_music)
    target_link_libraries(${target} PRIVATE knot_fuzz_music_core)
  endforeach()

  foreach(target knot_fuzz_splines knot_fuzz_tracks knot_fuzz_score knot_fuzz_rocket_track
                 knot_fuzz_rocket_xml knot_fuzz_rocket_live knot_fuzz_music_core knot_fuzz_wav
                 knot_fuzz_music knot_fuzz_texture_png)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(${target} PRIVATE ${fuzz_compile})
    target_link_options(${target} PRIVATE ${fuzz_link})
    target_link_libraries(${target} PRIVATE knot_warnings)
    if(NOT target STREQUAL knot_fuzz_splines)
      target_link_libraries(${target} PRIVATE knot_fuzz_splines)
    endif()
  endforeach()
endif()
