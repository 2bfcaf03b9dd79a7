// Whole text files and JSON text read with locations in the messages.
//   std::string text = readTextFile("plan.json");           // MissingInputError when it cannot
//   nlohmann::json doc = parseJsonText(text, "plan.json");  // DataError "plan.json: malformed JSON at line 3, column 7: ..."
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace trussmorph::core {

// The deepest nesting of arrays and objects a JSON input may have (docs/formats.md).
inline constexpr std::size_t kMaxJsonDepth = 64;

// Parses JSON text, turning syntax errors into DataError with line and column; a NUL byte or
// nesting deeper than kMaxJsonDepth is a DataError too.
nlohmann::json parseJsonText(const std::string& text, const std::string& origin);
// Reads a whole file; throws MissingInputError when it cannot be opened.
std::string readTextFile(const std::string& path);

}  // namespace trussmorph::core
