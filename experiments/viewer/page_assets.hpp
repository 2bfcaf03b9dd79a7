// The replay page's source files (HTML template, CSS, script, three.js and its licence), embedded
// into the binary at build time by embed_files.cmake, so `trussmorph view` reads no files but its inputs.
//   PageAssets assets = pageAssets();
//   std::string page(assets.html);   // then replace its @...@ placeholders (replay_page.cpp)
#pragma once

#include <string_view>

namespace trussmorph::viewer {

// In the order embed_files.cmake is given them (experiments/viewer/CMakeLists.txt).
struct PageAssets {
  std::string_view html;           // page.html: the template with placeholders
  std::string_view css;            // page.css
  std::string_view script;         // replay.js: decoding, replay, scene, controls, test API
  std::string_view three;          // three.min.js r111 from Debian's libjs-three
  std::string_view orbitControls;  // three.js examples/js/controls/OrbitControls.js
  std::string_view threeLicence;   // three-LICENSE.txt: three.js's MIT licence notice
};

PageAssets pageAssets();

}  // namespace trussmorph::viewer
