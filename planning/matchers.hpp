// The registry of matchers: {name, summary, factory} for each; the CLI's help texts, its error
// messages and sweep-spec validation take the names and summaries from here.
//   const MatcherEntry* entry = findMatcher("baseline");   // nullptr if unknown
//   PlanOutcome out = plan(source, target, PlanOptions{entry});
#pragma once

#include <span>
#include <string_view>

#include "planning/matcher.hpp"

namespace trussmorph::planning {

// Every matcher; the first is the default.
std::span<const MatcherEntry> matchers();
const MatcherEntry& defaultMatcher();
const MatcherEntry* findMatcher(std::string_view name);

}  // namespace trussmorph::planning
