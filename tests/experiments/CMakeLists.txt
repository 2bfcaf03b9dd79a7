trussmorph_add_test(experiments_tests
  SOURCES
    generate_cli_test.cpp
    plan_cli_test.cpp
    mechanics_cli_test.cpp
    structure_ref_cli_test.cpp
    sweep_spec_test.cpp
    sweep_cli_test.cpp
    sweep_resume_test.cpp
    sweep_shard_test.cpp
    sweep_plot_test.cpp
    hostile_input_test.cpp
    run_record_test.cpp
    registry_cli_test.cpp
  LIBS trussmorph::cli trussmorph::sweep)
