// The plan file (format "trussmorph.plan", version 1): JSON in and out.
//   writePlan(plan, "plan.json");                 // atomically
//   Plan back = readPlan("plan.json");            // throws DataError naming the item
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "planning/plan.hpp"

namespace trussmorph::planning {

nlohmann::json toJson(const Plan& plan);
Plan planFromJson(const nlohmann::json& doc, const std::string& origin);
// The largest plan file readPlan accepts (a 10k-bar tower's plan is about 110 MB).
inline constexpr std::uint64_t kMaxPlanFileBytes = std::uint64_t{1} << 30;  // 1 GiB
Plan readPlan(const std::string& path);
void writePlan(const Plan& plan, const std::string& path);

}  // namespace trussmorph::planning
