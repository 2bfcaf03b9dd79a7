// Short, printable excerpts of input for error messages: at most 60 characters, then "...";
// control bytes and bytes that are not UTF-8 shown as \xNN, so a message is one safe line.
//   throw DataError(where + ": unknown action '" + excerpt(field) + "'");
//   throw DataError(where + ": expected an object, got " + excerpt(jsonValue));
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace trussmorph::core {

inline constexpr std::size_t kExcerptLength = 60;

// `most` characters at most (a library's message quoting the input gets more room).
std::string excerpt(std::string_view text, std::size_t most = kExcerptLength);
inline std::string excerpt(const std::string& text, std::size_t most = kExcerptLength) {
  return excerpt(std::string_view(text), most);
}
inline std::string excerpt(const char* text, std::size_t most = kExcerptLength) { return excerpt(std::string_view(text), most); }
// Compact JSON (never throws on bad UTF-8 in strings), then as above.
std::string excerpt(const nlohmann::json& value);

}  // namespace trussmorph::core
