add_executable(trussmorph-bench
  main.cpp
  child.cpp
  spread.cpp
  power_fit.cpp
  table.cpp
  machine.cpp
  pairs.cpp
  repeat.cpp
  planner_bench.cpp
  engine_bench.cpp
  simulator_bench.cpp
  scaling_bench.cpp
  sweep_bench.cpp
  mechanics_bench.cpp
  order_bench.cpp
  order_speed_bench.cpp
)
# generated/git_describe.hpp: the commit the bench is built from, refreshed on every build.
set(TRUSSMORPH_DESCRIBE_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/git_describe.hpp)
add_custom_target(trussmorph-git-describe
  COMMAND ${CMAKE_COMMAND} -DGIT=${GIT_EXECUTABLE} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${TRUSSMORPH_DESCRIBE_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake
  BYPRODUCTS ${TRUSSMORPH_DESCRIBE_HEADER}
  COMMENT "git describe for the bench")
add_dependencies(trussmorph-bench trussmorph-git-describe)
# Out of the unity batches, so that a new commit recompiles this file alone.
set_source_files_properties(machine.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(trussmorph-bench PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(trussmorph-bench PRIVATE
  TRUSSMORPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  TRUSSMORPH_CLI_PATH="$<TARGET_FILE:trussmorph>")
target_link_libraries(trussmorph-bench PRIVATE trussmorph::agents trussmorph::planning trussmorph::engine trussmorph::core)
# The sweep part runs the CLI binary, so building the bench builds it too.
add_dependencies(trussmorph-bench trussmorph)
