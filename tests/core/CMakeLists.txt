trussmorph_add_test(core_tests
  SOURCES
    csv_test.cpp
    number_format_test.cpp
  LIBS trussmorph_core)
