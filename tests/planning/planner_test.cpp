#include <catch2/catch.hpp>

#include <random>

#include "brute_force_matcher.hpp"
#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/generate.hpp"
#include "planning/planner.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

namespace {

std::size_t countType(const Structure& s, BarType type) {
  std::size_t n = 0;
  for (const Bar& b : s.bars) n += typeOf(b) == type;
  return n;
}

// Properties every successful plan must have, beyond what checkPlan replays.
void requireGoodPlan(const PlanOutcome& out) {
  REQUIRE(out.status == PlanStatus::ok);
  const PlanCheck check = checkPlan(out.plan);
  INFO(check.violation);
  REQUIRE(check.ok);
  const PlanSummary& s = out.plan.summary;
  REQUIRE(s.cost >= s.matchingCost);
  REQUIRE(s.moving <= out.plan.source.bars.size() - s.kept);
  REQUIRE(s.kept + (out.plan.source.bars.size() - s.kept - s.leftover) + s.unbuilt == out.plan.target.bars.size());
}

}  // namespace

TEST_CASE("every built-in pair plans with zero invariant violations") {
  const auto names = builtinNames();
  for (const auto& from : names) {
    for (const auto& to : names) {
      if (from == to) continue;
      INFO(from << " -> " << to);
      requireGoodPlan(plan(*builtinStructure(from), *builtinStructure(to)));
    }
  }
}

TEST_CASE("random polycube pairs plan validly or are refused with a reason") {
  std::mt19937_64 rng(99);
  int planned = 0;
  int refused = 0;
  int bruteForced = 0;
  int larger = 0;
  int smaller = 0;
  for (int trial = 0; trial < 220; ++trial) {
    const bool tiny = trial % 4 == 0;  // small enough for the brute force
    const int sourceCubes = 1 + static_cast<int>(rng() % (tiny ? 2 : 6));
    const int targetCubes = 1 + static_cast<int>(rng() % (tiny ? 2 : 6));
    const Structure source = trial % 2 ? testing::randomDiagonalPolycube(rng, sourceCubes, 3)
                                       : generateRandomPolycube(sourceCubes, rng());
    const Structure target = testing::randomDiagonalPolycube(rng, targetCubes, 3);
    larger += source.bars.size() > target.bars.size();
    smaller += source.bars.size() < target.bars.size();
    const PlanOutcome out = plan(source, target);
    INFO("trial " << trial << ": " << source.bars.size() << " -> " << target.bars.size() << " bars");
    if (out.status != PlanStatus::ok) {
      REQUIRE_FALSE(out.reason.empty());
      REQUIRE_THAT(out.reason, Catch::Contains("no valid order") || Catch::Contains("no placement"));
      ++refused;
      continue;
    }
    requireGoodPlan(out);
    ++planned;
    const auto reference = tiny ? testing::bruteForceMatch(source, target, 40) : std::nullopt;
    if (reference && !reference->tooLarge) {
      REQUIRE(out.plan.summary.matchingCost == reference->cost);
      ++bruteForced;
    }
  }
  REQUIRE(planned + refused == 220);
  REQUIRE(planned >= 200);
  REQUIRE(bruteForced >= 20);
  REQUIRE(larger >= 40);
  REQUIRE(smaller >= 40);
}

TEST_CASE("random bar structures with any diagonal orientation plan validly or are refused") {
  std::mt19937_64 rng(5);
  int planned = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Structure source = testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 10), 3, trial % 5 == 0);
    const Structure target = testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 10), 3, trial % 5 == 0);
    const PlanOutcome out = plan(source, target);
    INFO("trial " << trial);
    if (out.status != PlanStatus::ok) {
      REQUIRE_FALSE(out.reason.empty());
      continue;
    }
    requireGoodPlan(out);
    const auto reference = testing::bruteForceMatch(source, target, 12);
    REQUIRE(reference);
    REQUIRE(out.plan.summary.matchingCost == reference->cost);
    ++planned;
  }
  REQUIRE(planned >= 150);
}

TEST_CASE("a one-bar source that must move is refused, naming the blocking element") {
  const Structure source{"one", {*makeBar({0, 0, 0}, {1, 0, 0})}};
  const Structure target{"post", {*makeBar({0, 0, 0}, {0, 0, 1})}};
  const PlanOutcome out = plan(source, target);
  REQUIRE(out.status == PlanStatus::infeasible);
  REQUIRE_THAT(out.reason, Catch::Contains("first blocking element 0") && Catch::Contains("last bar"));
}

TEST_CASE("G1 to G6 leaves exactly the surplus elements as leftovers") {
  const PlanOutcome out = plan(*builtinStructure("G1"), *builtinStructure("G6"));
  requireGoodPlan(out);
  const Structure g1 = *builtinStructure("G1");
  const Structure g6 = *builtinStructure("G6");
  const std::size_t surplus = (countType(g1, BarType::side) - countType(g6, BarType::side)) +
                              (countType(g1, BarType::diagonal) - countType(g6, BarType::diagonal));
  REQUIRE(out.plan.summary.leftover == surplus);
  REQUIRE(out.plan.summary.unbuilt == 0);
}

TEST_CASE("G6 to G1 leaves exactly the missing bars unbuilt") {
  const PlanOutcome out = plan(*builtinStructure("G6"), *builtinStructure("G1"));
  requireGoodPlan(out);
  REQUIRE(out.plan.summary.unbuilt == 8);
  REQUIRE(out.plan.summary.leftover == 0);
}
