cmake_minimum_required(VERSION 3.25)
project(trussmorph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TRUSSMORPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRUSSMORPH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TRUSSMORPH_BUILD_BENCH "Build the benchmarks" ON)
option(TRUSSMORPH_FUZZ "Also build the libFuzzer targets (clang, with TRUSSMORPH_SANITIZE): coverage on everything" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)

# Intel's JCC erratum (Skylake to Cascade Lake, as on the CI and bench machines): a jump that
# crosses or ends on a 32-byte boundary is not cached as decoded micro-ops, so which hot loop is
# hit changes with unrelated code changes (one made the 1k tower plan 1.14x slower with the same
# instructions). The assembler pads jumps off those boundaries; docs/decisions.md has the numbers.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-Wa,-mbranches-within-32B-boundaries TRUSSMORPH_PAD_JUMPS_GNU_AS)
if(TRUSSMORPH_PAD_JUMPS_GNU_AS)
  add_compile_options(-Wa,-mbranches-within-32B-boundaries)
else()
  check_cxx_compiler_flag(-mbranches-within-32B-boundaries TRUSSMORPH_PAD_JUMPS)
  if(TRUSSMORPH_PAD_JUMPS)
    add_compile_options(-mbranches-within-32B-boundaries)
  endif()
endif()
if(TRUSSMORPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The fuzz targets link against the sanitizer build's own libraries (docs/decisions.md, #15), so
# every object gets libFuzzer's coverage instrumentation; the targets themselves add -fsanitize=fuzzer.
if(TRUSSMORPH_FUZZ)
  if(NOT TRUSSMORPH_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRUSSMORPH_FUZZ needs clang and TRUSSMORPH_SANITIZE (the `sanitize` preset sets both)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS program_options)
find_package(spdlog REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

# git describe for provenance in the bench's outputs, taken at build time (cmake/GitDescribe.cmake).
find_package(Git QUIET)

add_subdirectory(core)
add_subdirectory(engine)
add_subdirectory(mechanics)
add_subdirectory(planning)
add_subdirectory(agents)
add_subdirectory(experiments)

if(TRUSSMORPH_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED CONFIG)
  include(CTest)
  include(Catch)
  enable_testing()
  add_subdirectory(tests)
endif()

if(TRUSSMORPH_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

if(TRUSSMORPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
