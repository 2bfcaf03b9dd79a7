// The plan file (format "trussmorph.plan", version 1): JSON in and out.
//   writePlan(plan, "plan.json");                 // atomically
//   Plan back = readPlan("plan.json");            // throws DataError naming the item
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planning/plan.hpp"

namespace trussmorph::planning {

nlohmann::json toJson(const Plan& plan);
Plan planFromJson(const nlohmann::json& doc, const std::string& origin);
Plan readPlan(const std::string& path);
void writePlan(const Plan& plan, const std::string& path);

}  // namespace trussmorph::planning
