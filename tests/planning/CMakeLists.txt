trussmorph_add_test(planning_tests
  SOURCES
    assignment_test.cpp
    grid_graph_test.cpp
    transport_test.cpp
    matcher_test.cpp
    matchers_test.cpp
    planner_test.cpp
    move_order_test.cpp
    check_plan_test.cpp
    plan_io_test.cpp
    structure_io_test.cpp
    structure_ref_test.cpp
    generate_test.cpp
    truss_graph_test.cpp
    live_structure_test.cpp
    structural_order_test.cpp
  LIBS trussmorph::planning)
