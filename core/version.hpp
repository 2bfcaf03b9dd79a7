// The build's version, with git describe, for provenance columns and --version.
//   std::string v = versionString();   // "0.1.0 (g1a2b3c4)"
#pragma once

#include <string>

namespace trussmorph::core {

std::string versionString();

}  // namespace trussmorph::core
