configure_file(version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

add_library(trussmorph_core
  log.cpp
  text_io.cpp
  excerpt.cpp
  atomic_file.cpp
  number_format.cpp
  csv.cpp
  ini_values.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
add_library(trussmorph::core ALIAS trussmorph_core)
target_include_directories(trussmorph_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_core PUBLIC nlohmann_json::nlohmann_json spdlog::spdlog PRIVATE Boost::program_options)
