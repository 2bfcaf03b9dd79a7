#include "planning/builtin.hpp"

#include <array>

namespace trussmorph::planning {

namespace {

struct BuiltinSpec {
  std::string_view name;
  std::vector<Node> cubes;
};

std::vector<BuiltinSpec> specs() {
  return {
      {"G1", {{1, 1, 0}, {0, 1, 0}, {2, 1, 0}, {1, 0, 0}, {1, 2, 0}, {1, 1, 1}}},
      {"G2", {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 4}, {0, 0, 5}}},
      {"G3", {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 4}, {1, 0, 0}}},
      {"G4", {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {1, 0, 3}, {2, 0, 3}}},
      {"G5", {{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {1, 0, 2}, {1, 0, 3}, {1, 0, 4}}},
      {"G6", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}}},
  };
}

}  // namespace

std::vector<std::string> builtinNames() {
  std::vector<std::string> names;
  for (const BuiltinSpec& s : specs()) names.emplace_back(s.name);
  return names;
}

std::optional<Structure> builtinStructure(std::string_view name) {
  for (const BuiltinSpec& s : specs()) {
    if (s.name == name) return fromCubes(std::string(s.name), s.cubes);
  }
  return std::nullopt;
}

}  // namespace trussmorph::planning
