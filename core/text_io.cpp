#include "core/text_io.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace trussmorph::core {

namespace {

using nlohmann::json;

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
constexpr std::uint64_t kGiB = std::uint64_t{1} << 30;

// A path in a message gets more room than other excerpts: directories make paths long.
constexpr std::size_t kPathExcerptLength = 200;

// "64 MiB", "4 GiB", or plain bytes.
std::string byteCount(std::uint64_t bytes) {
  if (bytes % kGiB == 0) return std::to_string(bytes / kGiB) + " GiB";
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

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

void requirePathWithoutNul(const std::string& path, const std::string& where) {
  if (path.find('\0') != std::string::npos) {
    throw DataError(where + ": the path '" + excerpt(path, kPathExcerptLength) + "' holds a NUL byte");
  }
}

std::string readTextFile(const std::string& path, std::uint64_t maxBytes) {
  requirePathWithoutNul(path, "cannot open a file");
  const std::string shown = excerpt(path, kPathExcerptLength);
  const auto tooLarge = [&] {
    return DataError(shown + ": larger than " + byteCount(maxBytes) + ", the most this kind of input may be (docs/formats.md)");
  };
  std::error_code ignored;
  const std::filesystem::file_status status = std::filesystem::status(path, ignored);
  if (std::filesystem::is_directory(status)) throw MissingInputError("cannot read '" + shown + "': is a directory");
  if (std::filesystem::is_regular_file(status) && std::filesystem::file_size(path, ignored) > maxBytes) throw tooLarge();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MissingInputError("cannot open '" + shown + "': " + std::strerror(errno));
  std::string text;
  std::array<char, 1 << 16> chunk{};
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > maxBytes) throw tooLarge();
    text.append(chunk.data(), got);
  }
  if (in.bad()) throw MissingInputError("cannot read '" + shown + "': " + std::strerror(errno));
  return text;
}

}  // namespace trussmorph::core
