trussmorph_add_test(agents_tests
  SOURCES
    timing_test.cpp
    trace_test.cpp
    reservations_test.cpp
    route_planner_test.cpp
    itinerary_test.cpp
    robot_assigner_test.cpp
    start_positions_test.cpp
    executor_test.cpp
    check_trace_test.cpp
    cli_test.cpp
    dispatch_policies_test.cpp
    move_dependencies_test.cpp
    critical_path_policy_test.cpp
  LIBS trussmorph::agents)
