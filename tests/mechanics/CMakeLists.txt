trussmorph_add_test(mechanics_tests
  SOURCES
    parameters_test.cpp
    closed_form_test.cpp
    element_test.cpp
    solver_test.cpp
    updatable_ldlt_test.cpp
  LIBS trussmorph_planning)
