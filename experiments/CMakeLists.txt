configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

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
  sweep_structures.cpp
  sweep_spec.cpp
  sweep_grid.cpp
  sweep_shard.cpp
  sweep_run.cpp
  sweep_row.cpp
  sweep_journal.cpp
  sweep_meta.cpp
  sweep_resume.cpp
  sweep_merge.cpp
  sweep_progress.cpp
  sweep_execute.cpp
  cmd_simulate.cpp
  cmd_check_trace.cpp
  paper_table.cpp
  plan_report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
target_include_directories(trussmorph_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(trussmorph_cli PRIVATE TRUSSMORPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(trussmorph_cli PUBLIC trussmorph_planning trussmorph_agents Boost::program_options spdlog::spdlog)

add_executable(trussmorph main.cpp)
target_link_libraries(trussmorph PRIVATE trussmorph_cli)

add_subdirectory(viewer)
