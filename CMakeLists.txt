cmake_minimum_required(VERSION 3.20)
project(softbench VERSION 0.6.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOFTBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SOFTBENCH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SOFTBENCH_BUILD_SIM "Build the MuJoCo simulator (needs libmujoco-dev, OSMesa)" ON)
option(SOFTBENCH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SOFTBENCH_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SoftbenchHelpers)
include(SoftbenchLayering)

if(SOFTBENCH_SANITIZE)
  # Undefined behaviour stops the program (a test fails) instead of printing and going on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SOFTBENCH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOFTBENCH_BUILD_FUZZ needs clang's libFuzzer: configure with CXX=clang++")
  endif()
  # libFuzzer's coverage feedback, in the readers only (tests/fuzz/coverage_allowlist.txt); only the
  # fuzz targets link its main().
  add_compile_options(-fsanitize=fuzzer-no-link
    -fsanitize-coverage-allowlist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_allowlist.txt)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt 9 REQUIRED)  # formatting of messages (common/json_fields.cc)
find_package(TBB REQUIRED)  # concurrent_bounded_queue (common/background_consumer.h)
find_package(Threads REQUIRED)
# Video input decodes with FFmpeg's libraries directly (vision/video_decoder.h says why).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)

# The source tree's data folders, baked into binaries as defaults (overridable at run time).
set(SOFTBENCH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(dataset)
if(SOFTBENCH_BUILD_SIM)
  add_subdirectory(sim)
endif()
add_subdirectory(vision)
add_subdirectory(learning)
add_subdirectory(report)
if(SOFTBENCH_BUILD_SIM)
  add_subdirectory(experiments)
endif()
add_subdirectory(apps)

if(SOFTBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SOFTBENCH_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SOFTBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Last, once every target exists: no library links a layer above it (cmake/SoftbenchLayering.cmake).
softbench_check_layering()
