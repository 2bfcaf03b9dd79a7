# libFuzzer targets, one per reader (docs/reliability.md), built in the `sanitize` preset
# (TRUSSMORPH_FUZZ, clang) against its libraries; each is also a CTest test of that suite that runs
# it for TRUSSMORPH_FUZZ_SECONDS from its seed corpus (corpus/<target>/), new inputs going to the
# build tree, so the committed corpus never changes under a run.
set(TRUSSMORPH_FUZZ_SECONDS 5 CACHE STRING "How long `ctest --preset sanitize` runs each fuzz target")
set(TRUSSMORPH_FUZZ_TARGETS
  structure_json_fuzz plan_json_fuzz trace_csv_fuzz timing_ini_fuzz mechanics_ini_fuzz start_file_fuzz
  sweep_spec_fuzz sweep_meta_fuzz structure_ref_fuzz)
foreach(target IN LISTS TRUSSMORPH_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE trussmorph::sweep)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${target})
  file(MAKE_DIRECTORY ${found} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  add_test(NAME "fuzz: ${target} runs ${TRUSSMORPH_FUZZ_SECONDS} s from its seed corpus with no crash and no failed property"
           COMMAND ${target} -max_total_time=${TRUSSMORPH_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${target}-
                   ${found} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
endforeach()
add_custom_target(fuzzers DEPENDS ${TRUSSMORPH_FUZZ_TARGETS})
