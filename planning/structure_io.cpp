#include "planning/structure_io.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <unordered_map>
#include <vector>

#include "planning/atomic_file.hpp"
#include "planning/builtin.hpp"
#include "planning/errors.hpp"
#include "planning/excerpt.hpp"
#include "planning/json_lattice.hpp"
#include "planning/log.hpp"

namespace trussmorph::planning {

namespace {

using nlohmann::json;

// Compact one-line JSON; never throws on bad UTF-8 in strings.
std::string compact(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

[[noreturn]] void fail(const std::string& origin, const std::string& item, const std::string& why) {
  throw DataError(origin + ": " + item + ": " + why);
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

const json* member(const json& doc, const char* key) {
  const auto it = doc.find(key);
  return it == doc.end() ? nullptr : &*it;
}

const json& arrayMember(const json& value, const std::string& origin, const std::string& key,
                        const std::string& itemShape) {
  if (!value.is_array()) fail(origin, key + " " + excerpt(value), "expected an array of " + itemShape);
  return value;
}

std::string readName(const json* value, const std::string& origin) {
  if (value == nullptr) return std::filesystem::path(origin).stem().string();
  if (!value->is_string() || value->get<std::string>().empty()) {
    fail(origin, "name " + excerpt(*value), "expected a non-empty string");
  }
  return value->get<std::string>();
}

std::vector<Node> readCubes(const json& cubes, const std::string& origin) {
  std::vector<Node> result;
  result.reserve(cubes.size());
  for (std::size_t i = 0; i < cubes.size(); ++i) {
    const std::string name = "cubes[" + std::to_string(i) + "]";
    const Node c = nodeFromJson(cubes[i], origin + ": " + name, kStructureCoordinateLimit - 1);
    if (c.z < 0) fail(origin, name + " " + toString(c), "negative z: a cube must lie on or above the ground (z >= 0)");
    result.push_back(c);
  }
  return result;
}

Bar readBar(const json& value, const std::string& origin, const std::string& name) {
  const Bar bar = barFromJson(value, origin + ": " + name, kStructureCoordinateLimit);
  if (bar.a.z < 0 || bar.b.z < 0) {
    fail(origin, name + " " + toString(bar), "negative z: nodes must lie on or above the ground (z >= 0)");
  }
  return bar;
}

// Appends the listed bars after the cubes' bars, dropping repeats of a location already present.
void appendBars(Structure& structure, const json& bars, const std::string& origin) {
  std::unordered_map<Bar, std::optional<std::size_t>, BarHash> firstListing;  // nullopt: a cube's bar
  firstListing.reserve(structure.bars.size() + bars.size());
  for (const Bar& b : structure.bars) firstListing.emplace(b, std::nullopt);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const std::string name = "bars[" + std::to_string(i) + "]";
    const Bar bar = readBar(bars[i], origin, name);
    const auto [it, inserted] = firstListing.try_emplace(bar, i);
    if (inserted) {
      structure.bars.push_back(bar);
    } else {
      const std::string first = it->second ? "bars[" + std::to_string(*it->second) + "]" : "a bar of the cubes";
      planningLog().debug("{}: {} {} repeats {}; kept the first", origin, name, toString(bar), first);
    }
  }
}

}  // namespace

Structure structureFromJson(const json& doc, const std::string& origin) {
  if (!doc.is_object()) {
    fail(origin, "top level " + excerpt(doc), "expected an object with \"cubes\" and/or \"bars\"");
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "name" && key != "cubes" && key != "bars") {
      fail(origin, "top-level key " + excerpt(json(key)), "unknown key (expected \"name\", \"cubes\" or \"bars\")");
    }
  }
  const json* cubes = member(doc, "cubes");
  const json* bars = member(doc, "bars");
  if (cubes == nullptr && bars == nullptr) fail(origin, "top level", "neither \"cubes\" nor \"bars\" given");

  std::vector<Node> cubeCorners;
  if (cubes != nullptr) cubeCorners = readCubes(arrayMember(*cubes, origin, "cubes", "[x,y,z]"), origin);
  Structure structure = fromCubes(readName(member(doc, "name"), origin), cubeCorners);
  if (bars != nullptr) appendBars(structure, arrayMember(*bars, origin, "bars", "[[x,y,z],[x,y,z]]"), origin);
  validate(structure, origin);
  return structure;
}

json toJson(const Structure& structure) {
  json bars = json::array();
  for (const Bar& b : structure.bars) bars.push_back(toJson(b));
  return {{"name", structure.name}, {"bars", std::move(bars)}};
}

std::string structureText(const Structure& structure) {
  std::string text = "{\n  \"name\": " + compact(json(structure.name)) + ",\n  \"bars\": [";
  for (std::size_t i = 0; i < structure.bars.size(); ++i) {
    text += (i == 0 ? "\n    " : ",\n    ") + toJson(structure.bars[i]).dump();
  }
  text += structure.bars.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return text;
}

Structure loadStructure(const std::string& nameOrPath) {
  if (std::optional<Structure> builtin = builtinStructure(nameOrPath)) return *std::move(builtin);
  return structureFromJson(parseJsonText(readTextFile(nameOrPath), nameOrPath), nameOrPath);
}

void writeStructure(const Structure& structure, const std::string& path) {
  writeFileAtomically(path, structureText(structure));
}

json parseJsonText(const std::string& text, const std::string& origin) {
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

}  // namespace trussmorph::planning
