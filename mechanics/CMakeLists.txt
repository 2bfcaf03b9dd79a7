add_library(trussmorph_mechanics
  model.cpp
  parameters.cpp
  element.cpp
  structure_solver.cpp
  analysis.cpp
)
target_include_directories(trussmorph_mechanics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_mechanics PUBLIC trussmorph_core Eigen3::Eigen Boost::program_options)
