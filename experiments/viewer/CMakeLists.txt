# The replay viewer: trussmorph_viewer encodes a plan (and trace) into one self-contained HTML page;
# the page's own files are embedded at build time, three.js from Debian's libjs-three.
set(TRUSSMORPH_THREE_DIR "/usr/share/javascript/three" CACHE PATH "three.js r111 (Debian libjs-three)")
set(viewer_assets
  html=${CMAKE_CURRENT_SOURCE_DIR}/page.html
  css=${CMAKE_CURRENT_SOURCE_DIR}/page.css
  script=${CMAKE_CURRENT_SOURCE_DIR}/replay.js
  three=${TRUSSMORPH_THREE_DIR}/three.min.js
  orbit=${TRUSSMORPH_THREE_DIR}/examples/js/controls/OrbitControls.js
  licence=${CMAKE_CURRENT_SOURCE_DIR}/three-LICENSE.txt)
set(asset_files "")
foreach(asset IN LISTS viewer_assets)
  string(REGEX REPLACE "^[a-z]+=" "" file "${asset}")
  list(APPEND asset_files "${file}")
endforeach()
string(REPLACE ";" "|" assets_arg "${viewer_assets}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp "-DASSETS=${assets_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding the replay page's files (three.js r111 from ${TRUSSMORPH_THREE_DIR})"
  VERBATIM)

add_library(trussmorph_viewer
  base64.cpp
  replay_data.cpp
  replay_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
target_include_directories(trussmorph_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trussmorph_viewer PUBLIC trussmorph_agents trussmorph_planning PRIVATE nlohmann_json::nlohmann_json)

target_sources(trussmorph_cli PRIVATE cmd_view.cpp)
target_link_libraries(trussmorph_cli PUBLIC trussmorph_viewer)
