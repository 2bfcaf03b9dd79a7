// The built-in structures G1..G6, reconstructions of the classes in the paper's Table I.
//   std::optional<Structure> g = builtinStructure("G2");   // nullopt for other names
//   for (auto& name : builtinNames()) ...
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::planning {

std::vector<std::string> builtinNames();
std::optional<Structure> builtinStructure(std::string_view name);

}  // namespace trussmorph::planning
