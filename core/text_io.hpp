// Whole text files and JSON text read with locations in the messages.
//   std::string text = readTextFile("plan.json", 1 << 30);  // MissingInputError when it cannot
//   nlohmann::json doc = parseJsonText(text, "plan.json");  // DataError "plan.json: malformed JSON at line 3, column 7: ..."
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace trussmorph::core {

// The deepest nesting of arrays and objects a JSON input may have (docs/formats.md).
inline constexpr std::size_t kMaxJsonDepth = 64;

// Parses JSON text, turning syntax errors into DataError with line and column; a NUL byte or
// nesting deeper than kMaxJsonDepth is a DataError too.
nlohmann::json parseJsonText(const std::string& text, const std::string& origin);
// Reads a whole file of at most `maxBytes` bytes (each format names its own limit). Throws
// MissingInputError when it cannot be opened or read, DataError when it is larger than
// `maxBytes` (a device such as /dev/zero is refused there, after `maxBytes` bytes) or when the
// path holds a NUL byte.
std::string readTextFile(const std::string& path, std::uint64_t maxBytes);
// Throws DataError "<where>: the path '...' holds a NUL byte" when it does: the system would
// open the file named by the text before the NUL instead.
void requirePathWithoutNul(const std::string& path, const std::string& where);

}  // namespace trussmorph::core
