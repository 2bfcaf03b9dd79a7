trussmorph_add_test(experiments_tests
  SOURCES
    generate_cli_test.cpp
    plan_cli_test.cpp
  LIBS trussmorph_cli)
