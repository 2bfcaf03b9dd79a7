#include <catch2/catch.hpp>

#include <string_view>

#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/matchers.hpp"
#include "planning/planner.hpp"
#include "tests/registry_checks.hpp"

using namespace trussmorph::planning;

TEST_CASE("every registered matcher is found by its name and nothing else is", "[matcher][registry]") {
  trussmorph::testing::requireWellFormedRegistry(matchers(), [](std::string_view n) { return findMatcher(n); });
  CHECK(findMatcher("Pruned") == nullptr);
  CHECK(&defaultMatcher() == &matchers().front());
  CHECK(defaultMatcher().name == "pruned");
  CHECK(PlanOptions{}.matcher == &defaultMatcher());
}

TEST_CASE("every registered matcher's factory gives a matcher that plans a built-in pair to a checked plan",
          "[matcher][registry]") {
  const Structure source = *builtinStructure("G2");
  const Structure target = *builtinStructure("G5");
  for (const MatcherEntry& entry : matchers()) {
    INFO(entry.name);
    REQUIRE(entry.make() != nullptr);
    const PlanOutcome out = plan(source, target, PlanOptions{&entry, &defaultMoveOrder(), std::nullopt});
    REQUIRE(out.status == PlanStatus::ok);
    CHECK(checkPlan(out.plan).ok);
    CHECK(out.stats.placements > 0);
    CHECK(out.stats.evaluated + out.stats.pruned == out.stats.placements);
    CHECK(out.plan.summary.matchingCost == plan(source, target).plan.summary.matchingCost);
  }
}
