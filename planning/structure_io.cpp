#include "planning/structure_io.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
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

const json* member(const json& doc, const char* key) {
  const auto it = doc.find(key);
  return it == doc.end() ? nullptr : &*it;
}

const json& arrayMember(const json& value, const std::string& origin, const std::string& key,
                        const std::string& itemShape) {
  if (!value.is_array()) fail(origin, key + " " + core::excerpt(value), "expected an array of " + itemShape);
  return value;
}

std::string readName(const json* value, const std::string& origin) {
  if (value == nullptr) return std::filesystem::path(origin).stem().string();
  if (!value->is_string() || value->get<std::string>().empty()) {
    fail(origin, "name " + core::excerpt(*value), "expected a non-empty string");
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
    fail(origin, "top level " + core::excerpt(doc), "expected an object with \"cubes\" and/or \"bars\"");
  }
  for (const auto& [key, value] : doc.items()) {
    if (key != "name" && key != "cubes" && key != "bars") {
      fail(origin, "top-level key " + core::excerpt(json(key)), "unknown key (expected \"name\", \"cubes\" or \"bars\")");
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

void writeStructure(const Structure& structure, const std::string& path) {
  core::writeFileAtomically(path, structureText(structure));
}

}  // namespace trussmorph::planning
