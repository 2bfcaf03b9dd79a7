add_library(trussmorph_agents
  log.cpp
  hinge_timing.cpp
  robot.cpp
  trace.cpp
  bar_index.cpp
  route_planner.cpp
  start_positions.cpp
  task.cpp
  move_dependencies.cpp
  lower_bound.cpp
  reservations.cpp
  itinerary.cpp
  robot_assigner.cpp
  step_off.cpp
  trace_recorder.cpp
  rule_monitor.cpp
  dispatch_policy.cpp
  dispatch_policies.cpp
  sequential_policy.cpp
  critical_path_policy.cpp
  window_policy.cpp
  executor.cpp
  summary.cpp
  check_trace.cpp
  structural_loads.cpp
)
add_library(trussmorph::agents ALIAS trussmorph_agents)
target_include_directories(trussmorph_agents PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_agents
  PUBLIC trussmorph::planning trussmorph::engine trussmorph::core Eigen3::Eigen spdlog::spdlog)
