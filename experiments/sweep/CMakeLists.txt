# The sweep library: a spec expanded into numbered runs, each run planned and simulated, its row
# journalled to runs.csv (resumable, shardable, mergeable) with runs.meta.json beside it.
add_library(trussmorph_sweep
  spec.cpp
  grid.cpp
  shard.cpp
  run.cpp
  run_record.cpp
  journal.cpp
  meta.cpp
  resume.cpp
  merge.cpp
  progress.cpp
  execute.cpp
)
add_library(trussmorph::sweep ALIAS trussmorph_sweep)
target_include_directories(trussmorph_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_sweep PUBLIC trussmorph::agents trussmorph::planning trussmorph::core PRIVATE spdlog::spdlog)
