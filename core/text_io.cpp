#include "core/text_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/errors.hpp"

namespace trussmorph::core {

namespace {

using nlohmann::json;

// Turns nlohmann's 1-based index of the last byte read into a 1-based line and column.
std::pair<std::size_t, std::size_t> lineAndColumn(const std::string& text, std::size_t byte) {
  const std::size_t index = std::min(byte == 0 ? 0 : byte - 1, text.size());
  const auto begin = text.begin();
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(begin, begin + static_cast<std::ptrdiff_t>(index), '\n'));
  const std::size_t lineStart = index == 0 ? 0 : text.rfind('\n', index - 1) + 1;  // npos + 1 == 0
  return {line, index - lineStart + 1};
}

// nlohmann's message without its "[json.exception.parse_error.101] parse error at ...: " prefix.
std::string reasonOf(const json::exception& e) {
  const std::string what = e.what();
  const std::size_t idEnd = what.find("] ");
  std::string reason = idEnd == std::string::npos ? what : what.substr(idEnd + 2);
  if (reason.starts_with("parse error")) {
    const std::size_t colon = reason.find(": ");
    if (colon != std::string::npos) reason.erase(0, colon + 2);
  }
  return reason;
}

// Refuses a NUL byte (nlohmann would stop reading there and ignore the rest) and nesting deeper
// than kMaxJsonDepth (the library's recursive printing and destruction would exhaust the stack).
void checkJsonShape(const std::string& text, const std::string& origin) {
  std::size_t depth = 0;
  bool inString = false;
  bool escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto at = [&] {
      const auto [line, column] = lineAndColumn(text, i + 1);
      return origin + ": line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
    };
    if (c == '\0') throw DataError(at() + "a NUL byte: not JSON text");
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw DataError(at() + "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

json parseJsonText(const std::string& text, const std::string& origin) {
  checkJsonShape(text, origin);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = lineAndColumn(text, e.byte);
    throw DataError(origin + ": malformed JSON at line " + std::to_string(line) + ", column " +
                    std::to_string(column) + ": " + reasonOf(e));
  } catch (const json::exception& e) {
    throw DataError(origin + ": malformed JSON: " + reasonOf(e));
  }
}

std::string readTextFile(const std::string& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) throw MissingInputError("cannot read '" + path + "': is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MissingInputError("cannot open '" + path + "': " + std::strerror(errno));
  try {
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure& e) {
    throw MissingInputError("cannot read '" + path + "': " + e.what());
  }
}

}  // namespace trussmorph::core
