// Plans for the agents tests: hand-made ones on a single cube and the planner's built-in pairs,
// plus a helper that simulates a plan and checks its trace with the independent checker.
//   planning::Plan p = handPlan(unitCube(), {oneHopMove(unitCube())});
//   CheckedRun run = simulateChecked(p, 4, "window");   // a policy of agents/dispatch_policies.hpp
#pragma once

#include <map>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "agents/check_trace.hpp"
#include "agents/executor.hpp"
#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/generate.hpp"
#include "planning/planner.hpp"
#include "tests/planning/random_structures.hpp"

namespace trussmorph::agents::testing {

using planning::Bar;
using planning::Node;

inline Bar bar(Node p, Node q) { return *planning::makeBar(p, q); }

inline planning::Structure unitCube() {
  const std::vector<Node> cubes{{0, 0, 0}};
  return planning::fromCubes("cube", cubes);
}

inline std::size_t elementAt(const planning::Structure& s, const Bar& b) {
  for (std::size_t i = 0; i < s.bars.size(); ++i) {
    if (s.bars[i] == b) return i;
  }
  FAIL("bar " << planning::toString(b) << " is not in the structure");
  return 0;
}

// A plan of the given moves whose target is its own end state and whose summary is what the
// plan checker observes.
inline planning::Plan handPlan(const planning::Structure& source, std::vector<planning::Move> moves) {
  planning::Plan p;
  p.source = source;
  p.moves = std::move(moves);
  p.target = planning::Structure{"target", planning::finalBars(p)};
  const planning::PlanCheck replay = planning::replayPlan(p);
  REQUIRE(replay.ok);
  p.summary = replay.observed;
  REQUIRE(planning::checkPlan(p).ok);
  return p;
}

inline planning::Move move(const planning::Structure& source, const Bar& from, planning::Location to,
                           std::vector<Node> path) {
  return planning::Move{elementAt(source, from), planning::typeOf(from), from, std::move(to), std::move(path)};
}

// The one-hop move on a unit cube (or a structure holding it): the top side (0,0,1)-(0,1,1)
// carried one hop, (0,0,1) -> (1,0,1), to a new side (1,0,1)-(2,0,1) outside the cube.
inline planning::Move oneHopMove(const planning::Structure& source) {
  return move(source, bar({0, 0, 1}, {0, 1, 1}), bar({1, 0, 1}, {2, 0, 1}), {{0, 0, 1}, {1, 0, 1}});
}

// The planner's plan for a built-in pair, computed once per process.
inline const planning::Plan& builtinPlan(const std::string& source, const std::string& target) {
  static std::map<std::pair<std::string, std::string>, planning::Plan> cache;
  const auto key = std::make_pair(source, target);
  auto it = cache.find(key);
  if (it == cache.end()) {
    planning::PlanOutcome out = planning::plan(*planning::builtinStructure(source), *planning::builtinStructure(target));
    REQUIRE(out.status == planning::PlanStatus::ok);
    it = cache.emplace(key, std::move(out.plan)).first;
  }
  return it->second;
}

// The source and target of a property test's attempt: random polycubes on even attempts, random
// bar structures on odd ones, of sizes that vary with the attempt.
inline std::pair<planning::Structure, planning::Structure> randomPair(std::mt19937_64& rng, int attempt) {
  const bool cubes = attempt % 2 == 0;
  planning::Structure source = cubes ? planning::generateRandomPolycube(2 + attempt % 5, rng())
                                     : planning::testing::randomBarStructure(rng, 6 + attempt % 10, 2, attempt % 4 == 1);
  planning::Structure target = cubes ? planning::generateRandomPolycube(2 + (attempt / 2) % 5, rng())
                                     : planning::testing::randomBarStructure(rng, 6 + attempt % 10, 2, attempt % 4 == 1);
  return {std::move(source), std::move(target)};
}

struct CheckedRun {
  SimResult result;
  TraceCheck check;
};

inline CheckedRun simulateChecked(const planning::Plan& plan, int robots, std::string_view policy, std::uint64_t seed = 0) {
  SimOptions options;
  options.robots = robots;
  options.policy = findDispatchPolicy(policy);
  REQUIRE(options.policy != nullptr);
  options.seed = seed;
  options.check = true;
  CheckedRun run{simulate(plan, options), {}};
  run.check = checkTrace(run.result.trace, plan, options.timing);
  return run;
}

// The run completed, its trace checks and its final structure is the plan's.
inline void requireGoodRun(const CheckedRun& run, const planning::Plan& plan) {
  INFO(run.result.reason);
  REQUIRE(run.result.status == SimStatus::completed);
  INFO(run.check.violation);
  REQUIRE(run.check.ok);
  REQUIRE(run.result.finalBars == planning::finalBars(plan));
  REQUIRE(run.result.movesDone == plan.moves.size());
}

}  // namespace trussmorph::agents::testing
