add_library(trussmorph_planning
  lattice.cpp
  structure.cpp
  placement.cpp
  plan.cpp
  log.cpp
  builtin.cpp
  json_lattice.cpp
  structure_io.cpp
  structure_ref.cpp
  generate.cpp
  truss_graph.cpp
  lattice_box.cpp
  grid_graph.cpp
  assignment.cpp
  transport.cpp
  placement_search.cpp
  pruned_matcher.cpp
  baseline_matcher.cpp
  matchers.cpp
  structural_rule.cpp
  live_structure.cpp
  order_state.cpp
  order_steps.cpp
  store_free_search.cpp
  store_retiming.cpp
  default_order.cpp
  paper_order.cpp
  greedy_order.cpp
  move_orders.cpp
  planner.cpp
  check_plan.cpp
  plan_io.cpp
  structural_members.cpp
  structural_check.cpp
)
add_library(trussmorph::planning ALIAS trussmorph_planning)
target_include_directories(trussmorph_planning PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(trussmorph_planning
  PUBLIC trussmorph::core trussmorph::mechanics nlohmann_json::nlohmann_json spdlog::spdlog Boost::headers
  PRIVATE Threads::Threads)
