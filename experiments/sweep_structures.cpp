#include "experiments/sweep_structures.hpp"

#include <algorithm>
#include <map>
#include <string_view>

#include "core/errors.hpp"
#include "experiments/parse_integer.hpp"
#include "planning/generate.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

constexpr std::string_view kBox = "box:";
constexpr std::string_view kTower = "tower:";
constexpr std::string_view kRandom = "random:";

bool startsWith(const std::string& text, std::string_view prefix) { return text.rfind(prefix, 0) == 0; }

template <typename T>
T number(std::string_view text, const std::string& ref, const std::string& origin) {
  return parseInteger<T, DataError>(text, origin + ": '" + ref + "'");
}

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

struct Box {
  int width, depth, height;
};

Box parseBox(const std::string& ref, const std::string& origin) {
  const auto sides = split(std::string_view(ref).substr(kBox.size()), 'x');
  if (sides.size() != 3) throw DataError(origin + ": '" + ref + "': expected box:WxDxH, e.g. box:3x3x2");
  return {number<int>(sides[0], ref, origin), number<int>(sides[1], ref, origin), number<int>(sides[2], ref, origin)};
}

// "key=value,..." after the "random:" prefix; every key in `required`, no others.
std::map<std::string, std::uint64_t> parseRandomKeys(const std::string& ref, const std::vector<std::string>& required,
                                                     const std::string& origin) {
  std::map<std::string, std::uint64_t> keys;
  for (std::string_view item : split(std::string_view(ref).substr(kRandom.size()), ',')) {
    const std::size_t equals = item.find('=');
    const std::string key(item.substr(0, equals));
    if (equals == std::string_view::npos || keys.count(key)) {
      throw DataError(origin + ": '" + ref + "': expected distinct key=value items, got '" + std::string(item) + "'");
    }
    keys[key] = number<std::uint64_t>(item.substr(equals + 1), ref, origin);
  }
  for (const std::string& key : required) {
    if (!keys.count(key)) throw DataError(origin + ": '" + ref + "': missing " + key + "=");
  }
  for (const auto& [key, value] : keys) {
    if (std::find(required.begin(), required.end(), key) == required.end()) {
      throw DataError(origin + ": '" + ref + "': unknown key '" + key + "'");
    }
  }
  if (keys.at("cubes") < 1 || keys.at("cubes") > 1000000) {
    throw DataError(origin + ": '" + ref + "': cubes must be between 1 and 1000000");
  }
  return keys;
}

std::string randomRef(std::uint64_t cubes, std::uint64_t seed) {
  return std::string(kRandom) + "cubes=" + std::to_string(cubes) + ",seed=" + std::to_string(seed);
}

}  // namespace

void checkStructureRef(const std::string& ref, const std::string& origin) {
  if (startsWith(ref, kBox)) {
    const Box box = parseBox(ref, origin);
    if (box.width < 1 || box.depth < 1 || box.height < 1) throw DataError(origin + ": '" + ref + "': sides must be >= 1");
  } else if (startsWith(ref, kTower)) {
    if (number<int>(std::string_view(ref).substr(kTower.size()), ref, origin) < 1) {
      throw DataError(origin + ": '" + ref + "': height must be >= 1");
    }
  } else if (startsWith(ref, kRandom)) {
    parseRandomKeys(ref, {"cubes", "seed"}, origin);
  }
}

planning::Structure loadStructureRef(const std::string& ref) {
  if (startsWith(ref, kBox)) {
    const Box box = parseBox(ref, ref);
    return planning::generateBox(box.width, box.depth, box.height);
  }
  if (startsWith(ref, kTower)) return planning::generateTower(number<int>(std::string_view(ref).substr(kTower.size()), ref, ref));
  if (startsWith(ref, kRandom)) {
    const auto keys = parseRandomKeys(ref, {"cubes", "seed"}, ref);
    return planning::generateRandomPolycube(static_cast<int>(keys.at("cubes")), keys.at("seed"));
  }
  return planning::loadStructure(ref);
}

std::optional<std::vector<std::pair<std::string, std::string>>> expandRandomFamily(const std::string& item,
                                                                                   const std::string& origin) {
  if (!startsWith(item, kRandom) || item.find("count=") == std::string::npos) return std::nullopt;
  const auto keys = parseRandomKeys(item, {"count", "cubes", "seed"}, origin);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::uint64_t i = 0; i < keys.at("count"); ++i) {
    const std::uint64_t seed = keys.at("seed") + 2 * i;
    pairs.emplace_back(randomRef(keys.at("cubes"), seed), randomRef(keys.at("cubes"), seed + 1));
  }
  return pairs;
}

}  // namespace trussmorph::experiments
