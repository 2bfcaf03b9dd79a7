// JSON forms of lattice items: a node is [x, y, z], a bar is [[x,y,z], [x,y,z]]; and integers
// read from JSON with a range check (never wrapped).
//   Node n = nodeFromJson(doc["node"], "plan.json: moves[3].to.node");   // DataError on bad shape
//   long long k = integerFromJson(doc["kept"], 0, 1'000'000, "plan.json: summary.kept");
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

nlohmann::json toJson(const Node& node);
nlohmann::json toJson(const Bar& bar);

// The integer `value` holds, when it is one from lo to hi; else DataError naming `where`.
long long integerFromJson(const nlohmann::json& value, long long lo, long long hi, const std::string& where);

// `where` names the item in error messages ("file: bars[3]"). Every coordinate must lie within
// +-limit (lattice.hpp).
Node nodeFromJson(const nlohmann::json& value, const std::string& where, int limit = kCoordinateLimit);
Bar barFromJson(const nlohmann::json& value, const std::string& where, int limit = kCoordinateLimit);

}  // namespace trussmorph::planning
