#include "planning/matchers.hpp"

#include <array>

namespace trussmorph::planning {

// A new matcher: its own file defining its factory, the declaration here and a line in the table.
std::unique_ptr<Matcher> makePrunedMatcher();    // pruned_matcher.cpp
std::unique_ptr<Matcher> makeBaselineMatcher();  // baseline_matcher.cpp

namespace {

constexpr std::array kMatchers{
    MatcherEntry{"pruned",
                 "exact; skips placements by a proven lower bound and solves each as a min-cost flow",
                 makePrunedMatcher},
    MatcherEntry{"baseline", "the paper's method: every placement, a dense cost matrix and the Hungarian method",
                 makeBaselineMatcher},
};

}  // namespace

std::span<const MatcherEntry> matchers() { return kMatchers; }

const MatcherEntry& defaultMatcher() { return kMatchers.front(); }

const MatcherEntry* findMatcher(std::string_view name) { return core::findEntry(matchers(), name); }

}  // namespace trussmorph::planning
