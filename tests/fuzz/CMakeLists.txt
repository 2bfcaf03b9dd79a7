# libFuzzer targets, one per reader (docs/reliability.md). Built by the `fuzz` preset only.
set(TRUSSMORPH_FUZZ_TARGETS
  structure_json_fuzz plan_json_fuzz trace_csv_fuzz timing_ini_fuzz start_file_fuzz
  sweep_spec_fuzz sweep_meta_fuzz structure_ref_fuzz)
foreach(target IN LISTS TRUSSMORPH_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE trussmorph::cli)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzzers DEPENDS ${TRUSSMORPH_FUZZ_TARGETS})
