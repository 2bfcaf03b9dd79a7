add_library(trussmorph_mechanics
  model.cpp
  parameters.cpp
  element.cpp
  updatable_ldlt.cpp
  structure_solver.cpp
  analysis.cpp
)
add_library(trussmorph::mechanics ALIAS trussmorph_mechanics)
target_include_directories(trussmorph_mechanics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_mechanics PUBLIC trussmorph::core Eigen3::Eigen)
