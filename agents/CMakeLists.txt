add_library(trussmorph_agents
  log.cpp
  hinge_timing.cpp
  robot.cpp
  trace.cpp
  bar_index.cpp
  structure_state.cpp
  route_planner.cpp
  start_positions.cpp
  task.cpp
  reservations.cpp
  dispatch_policy.cpp
  executor.cpp
  summary.cpp
  check_trace.cpp
  structural_loads.cpp
)
target_include_directories(trussmorph_agents PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_agents
  PUBLIC trussmorph_planning trussmorph_engine Eigen3::Eigen Boost::program_options spdlog::spdlog)
