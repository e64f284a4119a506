# knot: a 320x200 fixed-point demo engine driven by spline tracks.
cmake_minimum_required(VERSION 3.25)
project(knot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KNOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KNOT_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(KNOT_BUILD_PLAYER "Build the SDL2 player into knot" ON)
# The llvmpipe reference program (bench/llvmpipe, needs EGL and OpenGL ES): off
# by default and in CI; scripts/bench-llvmpipe turns it on in its own build.
option(KNOT_LLVMPIPE_BENCH "Build bench/llvmpipe, the Mesa llvmpipe reference for knot bench" OFF)

# Every frame must be bit-exact across compilers and optimisation levels:
# no fused multiply-add contraction, never fast-math.
add_compile_options(-ffp-contract=off -fno-fast-math)
option(KNOT_TSAN "Build with ThreadSanitizer (not with KNOT_SANITIZE: the two cannot share a process)" OFF)
if(KNOT_SANITIZE AND KNOT_TSAN)
  message(FATAL_ERROR "KNOT_SANITIZE and KNOT_TSAN exclude each other: build them in two folders")
endif()
if(KNOT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(KNOT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Warnings are errors in the project's own code only (not in Debian's headers,
# which are included as system headers).
add_library(knot_warnings INTERFACE)
target_compile_options(knot_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 at -O3 reports impossible overlaps inside std::string's own
  # operator+ (GCC bug 105651); the warning is wrong there, not our code.
  target_compile_options(knot_warnings INTERFACE -Wno-restrict)
endif()

find_package(glm CONFIG REQUIRED)
find_package(doctest CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(EXPAT REQUIRED) # .rocket XML files
find_package(Threads REQUIRED)
if(KNOT_BUILD_PLAYER)
  find_package(SDL2 CONFIG REQUIRED)
else()
  # Without the player SDL2 is still used, when it is there, to read WAV music.
  find_package(SDL2 CONFIG QUIET)
endif()
# Tracker modules (MOD, XM, S3M, IT) for --music: Debian's libxmp-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(XMP REQUIRED IMPORTED_TARGET libxmp)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)

add_subdirectory(splines)
add_subdirectory(engine)
add_subdirectory(effects)
add_subdirectory(tools)
if(KNOT_LLVMPIPE_BENCH)
  add_subdirectory(bench/llvmpipe)
endif()

enable_testing()
add_subdirectory(tests)
