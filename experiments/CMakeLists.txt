add_subdirectory(sweep)

# The trussmorph command line: one file per subcommand, shared option handling, the exit codes.
add_library(trussmorph_cli
  cli.cpp
  options.cpp
  cmd_plan.cpp
  cmd_analyse.cpp
  mechanics_options.cpp
  cmd_generate.cpp
  cmd_demo.cpp
  cmd_sweep.cpp
  cmd_merge.cpp
  cmd_simulate.cpp
  cmd_check_trace.cpp
  paper_table.cpp
  plan_report.cpp
)
add_library(trussmorph::cli ALIAS trussmorph_cli)
target_include_directories(trussmorph_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_cli PUBLIC trussmorph::sweep trussmorph::agents trussmorph::planning trussmorph::core Boost::program_options spdlog::spdlog)

add_executable(trussmorph main.cpp)
target_link_libraries(trussmorph PRIVATE trussmorph::cli)

add_subdirectory(viewer)
