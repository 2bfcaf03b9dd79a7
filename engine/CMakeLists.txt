add_library(trussmorph_engine
  simulation.cpp
)
add_library(trussmorph::engine ALIAS trussmorph_engine)
target_include_directories(trussmorph_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_engine PRIVATE trussmorph::core)
