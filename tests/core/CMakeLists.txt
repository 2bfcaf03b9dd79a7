trussmorph_add_test(core_tests
  SOURCES
    atomic_file_test.cpp
    csv_test.cpp
    number_format_test.cpp
    registry_test.cpp
    text_io_test.cpp
  LIBS trussmorph::core)
