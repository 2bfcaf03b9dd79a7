#include "planning/structure_ref.hpp"

#include <algorithm>
#include <map>
#include <string_view>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/parse_integer.hpp"
#include "core/text_io.hpp"
#include "planning/builtin.hpp"
#include "planning/generate.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::string_view kBox = "box:";
constexpr std::string_view kTower = "tower:";
constexpr std::string_view kRandom = "random:";
constexpr auto kMaxCubes = static_cast<std::uint64_t>(kMaxGeneratedCubes);

// Reports a malformed reference as "<origin>: '<text>': <why>".
class RefParser {
 public:
  RefParser(const std::string& text, const std::string& origin) : text_(text), where_(origin + ": '" + core::excerpt(text) + "'") {}

  [[noreturn]] void fail(const std::string& why) const { throw DataError(where_ + ": " + why); }

  template <typename T>
  T number(std::string_view digits) const {
    return core::parseInteger<T, DataError>(digits, where_);
  }

  // A size in [1, kMaxCubes].
  int size(std::string_view digits, const char* what) const {
    const auto value = number<std::uint64_t>(digits);
    if (value < 1 || value > kMaxCubes) fail(std::string(what) + " must be between 1 and " + std::to_string(kMaxCubes));
    return static_cast<int>(value);
  }

  std::string_view after(std::string_view prefix) const { return std::string_view(text_).substr(prefix.size()); }

 private:
  const std::string& text_;
  std::string where_;
};

bool startsWith(const std::string& text, std::string_view prefix) { return text.rfind(prefix, 0) == 0; }

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

void parseBox(const RefParser& p, StructureRef& ref) {
  const auto sides = split(p.after(kBox), 'x');
  if (sides.size() != 3) p.fail("expected box:WxDxH, e.g. box:3x3x2");
  ref.width = p.size(sides[0], "a side");
  ref.depth = p.size(sides[1], "a side");
  ref.height = p.size(sides[2], "a side");
  const auto cubes = static_cast<std::uint64_t>(ref.width) * static_cast<std::uint64_t>(ref.depth) *
                     static_cast<std::uint64_t>(ref.height);
  if (cubes > kMaxCubes) p.fail("more than the limit of " + std::to_string(kMaxCubes) + " cubes");
}

// "key=value,..." after "random:"; every key in `required`, no others.
std::map<std::string, std::uint64_t> parseRandomKeys(const RefParser& p, const std::vector<std::string>& required) {
  std::map<std::string, std::uint64_t> keys;
  for (std::string_view item : split(p.after(kRandom), ',')) {
    const std::size_t equals = item.find('=');
    const std::string key(item.substr(0, equals));
    if (equals == std::string_view::npos || keys.count(key)) {
      p.fail("expected distinct key=value items, got '" + core::excerpt(item) + "'");
    }
    keys[key] = p.number<std::uint64_t>(item.substr(equals + 1));
  }
  for (const std::string& key : required) {
    if (!keys.count(key)) p.fail("missing " + key + "=");
  }
  for (const auto& [key, value] : keys) {
    if (std::find(required.begin(), required.end(), key) == required.end()) p.fail("unknown key '" + core::excerpt(key) + "'");
  }
  if (keys.at("cubes") < 1 || keys.at("cubes") > kMaxCubes) {
    p.fail("cubes must be between 1 and " + std::to_string(kMaxCubes));
  }
  return keys;
}

StructureRef randomRef(int cubes, std::uint64_t seed) {
  StructureRef ref;
  ref.kind = StructureRef::Kind::random;
  ref.text = randomStructureRef(cubes, seed);
  ref.cubes = cubes;
  ref.seed = seed;
  return ref;
}

}  // namespace

const std::string& structureRefGrammar() {
  static const std::string grammar =
      "a built-in name (G1..G6), box:WxDxH, tower:H, random:cubes=N,seed=S or a structure file (JSON)";
  return grammar;
}

StructureRef parseStructureRef(const std::string& text, const std::string& origin) {
  const RefParser p(text, origin);
  StructureRef ref;
  ref.text = text;
  if (text.empty()) p.fail("empty structure reference (expected " + structureRefGrammar() + ")");
  if (startsWith(text, kBox)) {
    ref.kind = StructureRef::Kind::box;
    parseBox(p, ref);
  } else if (startsWith(text, kTower)) {
    ref.kind = StructureRef::Kind::tower;
    ref.height = p.size(p.after(kTower), "the height");
  } else if (startsWith(text, kRandom)) {
    const auto keys = parseRandomKeys(p, {"cubes", "seed"});
    return randomRef(static_cast<int>(keys.at("cubes")), keys.at("seed"));
  } else if (builtinStructure(text)) {
    ref.kind = StructureRef::Kind::builtin;
  }
  return ref;
}

std::string randomStructureRef(int cubes, std::uint64_t seed) {
  return std::string(kRandom) + "cubes=" + std::to_string(cubes) + ",seed=" + std::to_string(seed);
}

std::optional<std::vector<std::pair<StructureRef, StructureRef>>> parseRandomFamily(const std::string& text,
                                                                                     const std::string& origin) {
  if (!startsWith(text, kRandom) || text.find("count=") == std::string::npos) return std::nullopt;
  const RefParser p(text, origin);
  const auto keys = parseRandomKeys(p, {"count", "cubes", "seed"});
  if (keys.at("count") < 1 || keys.at("count") > kMaxRandomPairs) {
    p.fail("count must be between 1 and " + std::to_string(kMaxRandomPairs));
  }
  const int cubes = static_cast<int>(keys.at("cubes"));
  std::vector<std::pair<StructureRef, StructureRef>> pairs;
  for (std::uint64_t i = 0; i < keys.at("count"); ++i) {
    const std::uint64_t seed = keys.at("seed") + 2 * i;
    pairs.emplace_back(randomRef(cubes, seed), randomRef(cubes, seed + 1));
  }
  return pairs;
}

Structure loadStructure(const StructureRef& ref) {
  switch (ref.kind) {
    case StructureRef::Kind::builtin:
      return *builtinStructure(ref.text);
    case StructureRef::Kind::box:
      return generateBox(ref.width, ref.depth, ref.height);
    case StructureRef::Kind::tower:
      return generateTower(ref.height);
    case StructureRef::Kind::random:
      return generateRandomPolycube(ref.cubes, ref.seed);
    case StructureRef::Kind::file:
      break;
  }
  return structureFromJson(core::parseJsonText(core::readTextFile(ref.text), ref.text), ref.text);
}

Structure loadStructure(const std::string& ref) { return loadStructure(parseStructureRef(ref, "structure reference")); }

}  // namespace trussmorph::planning
