cmake_minimum_required(VERSION 3.25)
project(trussmorph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TRUSSMORPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRUSSMORPH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TRUSSMORPH_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(TRUSSMORPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS program_options)
find_package(spdlog REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

# Version string with git describe, for provenance in outputs.
find_package(Git QUIET)
set(TRUSSMORPH_GIT_DESCRIBE "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE TRUSSMORPH_GIT_DESCRIBE
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT TRUSSMORPH_GIT_DESCRIBE)
    set(TRUSSMORPH_GIT_DESCRIBE "unknown")
  endif()
endif()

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

if(TRUSSMORPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
