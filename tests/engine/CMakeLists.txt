find_package(Threads REQUIRED)
trussmorph_add_test(engine_tests
  SOURCES simulation_test.cpp event_queue_test.cpp cancel_memory_test.cpp
  LIBS trussmorph::engine Threads::Threads)
