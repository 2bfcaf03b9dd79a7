# trussmorph_add_test(NAME SOURCES... LIBS ...): one Catch2 executable, cases discovered by CTest.
function(trussmorph_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Catch2::Catch2WithMain)
  target_compile_definitions(${name} PRIVATE
    TRUSSMORPH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data"
    TRUSSMORPH_CLI="$<TARGET_FILE:trussmorph>"
    TRUSSMORPH_REFERENCE="${PROJECT_SOURCE_DIR}/../shared/reference")
  add_dependencies(${name} trussmorph)
  catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(core)
add_subdirectory(engine)
add_subdirectory(planning)
add_subdirectory(mechanics)
add_subdirectory(agents)
add_subdirectory(experiments)
add_subdirectory(slurm)
add_subdirectory(viewer)

# Names with ';' are split by CTest and never run; the second test shows the check catches one.
set(catch_test_executables core_tests engine_tests planning_tests agents_tests experiments_tests viewer_tests)
list(TRANSFORM catch_test_executables REPLACE "(.+)" "$<TARGET_FILE:\\1>")
add_test(NAME "no Catch test name holds a semicolon"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh ${catch_test_executables})
add_test(NAME "the test-name check rejects a name with a semicolon"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh ${CMAKE_CURRENT_SOURCE_DIR}/data/test-names/lists_a_semicolon.sh)
set_tests_properties("the test-name check rejects a name with a semicolon" PROPERTIES
                     PASS_REGULAR_EXPRESSION "lists_a_semicolon.sh: test names with a semicolon:\na name")
