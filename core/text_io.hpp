// Whole text files and JSON text read with locations in the messages.
//   std::string text = readTextFile("plan.json");           // MissingInputError when it cannot
//   nlohmann::json doc = parseJsonText(text, "plan.json");  // DataError "plan.json: malformed JSON at line 3, column 7: ..."
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace trussmorph::core {

// Parses JSON text, turning syntax errors into DataError with line and column.
nlohmann::json parseJsonText(const std::string& text, const std::string& origin);
// Reads a whole file; throws MissingInputError when it cannot be opened.
std::string readTextFile(const std::string& path);

}  // namespace trussmorph::core
