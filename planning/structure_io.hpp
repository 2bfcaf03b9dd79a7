// Structure files (JSON) and built-in names, read and written.
//   Structure s = loadStructure("G3");            // any structure reference (structure_ref.hpp)
//   writeStructure(s, "tower.json");              // atomically: complete file or none
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/structure.hpp"

namespace trussmorph::planning {

// Parses {"name": ..., "cubes": [[x,y,z]...], "bars": [[[x,y,z],[x,y,z]]...]} and validates it.
// Throws DataError naming `origin`, the item and the reason.
Structure structureFromJson(const nlohmann::json& doc, const std::string& origin);
nlohmann::json toJson(const Structure& structure);
// The file text: {"name", "bars"} with one bar per line, in structure order; same structure,
// same bytes.
std::string structureText(const Structure& structure);

// The structure a reference names (structure_ref.hpp: built-in, generator or file). Throws
// DataError for a malformed reference or file, MissingInputError for a file it cannot open.
Structure loadStructure(const std::string& ref);
void writeStructure(const Structure& structure, const std::string& path);

}  // namespace trussmorph::planning
