// JSON forms of lattice items: a node is [x, y, z], a bar is [[x,y,z], [x,y,z]].
//   Node n = nodeFromJson(doc["node"], "plan.json: moves[3].to.node");   // DataError on bad shape
//   nlohmann::json j = toJson(bar);
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

nlohmann::json toJson(const Node& node);
nlohmann::json toJson(const Bar& bar);

// `where` names the item in error messages ("file: bars[3]").
Node nodeFromJson(const nlohmann::json& value, const std::string& where);
Bar barFromJson(const nlohmann::json& value, const std::string& where);

}  // namespace trussmorph::planning
