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
target_include_directories(trussmorph-bench PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(trussmorph-bench PRIVATE
  TRUSSMORPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  TRUSSMORPH_GIT_DESCRIBE="${TRUSSMORPH_GIT_DESCRIBE}"
  TRUSSMORPH_CLI_PATH="$<TARGET_FILE:trussmorph>")
target_link_libraries(trussmorph-bench PRIVATE trussmorph::agents trussmorph::planning trussmorph::engine trussmorph::core)
# The sweep part runs the CLI binary, so building the bench builds it too.
add_dependencies(trussmorph-bench trussmorph)
