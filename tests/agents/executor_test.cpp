#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <map>
#include <random>

#include "agents/move_dependencies.hpp"
#include "agents/summary.hpp"
#include "core/errors.hpp"
#include "planning/generate.hpp"
#include "sim_fixtures.hpp"
#include "tests/planning/random_structures.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;
using namespace trussmorph::agents::testing;

namespace {

std::size_t loadedHops(const Trace& trace) {
  std::size_t hops = 0;
  for (const TraceRow& r : trace) hops += r.action == Action::translate && r.element ? 1 : 0;
  return hops;
}

// Elements in the order the trace picks them up (detach or retrieve).
std::vector<std::size_t> pickUpOrder(const Trace& trace) {
  std::vector<std::size_t> order;
  for (const TraceRow& r : trace) {
    if (r.action == Action::detach || r.action == Action::retrieve) order.push_back(*r.element);
  }
  return order;
}

// Checks run.result.bound against the trace: every move took at least its minimum duration
// (from the grip before its detach, or its retrieve, to the end of its attach or store), and the
// makespan is not below the bound.
void requireWithinBound(const CheckedRun& run, const planning::Plan& plan, const HingeTiming& timing) {
  const BarIndex index(plan);
  const std::vector<double> minimum = minimumSeconds(tasksFromPlan(plan, index), index, timing);
  std::map<std::size_t, std::deque<double>> byElement;  // each element's moves in plan order
  for (std::size_t m = 0; m < plan.moves.size(); ++m) byElement[plan.moves[m].element].push_back(minimum[m]);
  std::map<std::size_t, double> since;       // robot -> start of the move it carries out
  std::map<std::size_t, double> lastStart;   // robot -> start of its previous row
  for (const TraceRow& r : run.result.trace) {
    if (r.action == Action::detach) since[r.robot] = lastStart[r.robot];
    if (r.action == Action::retrieve) since[r.robot] = r.start;
    if (r.action == Action::attach || r.action == Action::store) {
      std::deque<double>& left = byElement[*r.element];
      REQUIRE(!left.empty());
      CHECK(r.end - since[r.robot] >= left.front() - 1e-9);
      left.pop_front();
    }
    lastStart[r.robot] = r.start;
  }
  const LowerBound& b = run.result.bound;
  CHECK(b.seconds >= b.criticalPath);
  CHECK(b.criticalPath > 0);
  CHECK(run.result.makespan >= b.seconds - 1e-9);
}

}  // namespace

TEST_CASE("one robot carries a side one hop along the plan's path", "[executor]") {
  const planning::Structure cube = unitCube();
  const planning::Plan plan = handPlan(cube, {oneHopMove(cube)});
  const CheckedRun run = simulateChecked(plan, 1, "sequential");
  requireGoodRun(run, plan);
  CHECK(loadedHops(run.result.trace) == 1);
  CHECK(run.check.loadedHops == 1);
  CHECK(run.result.makespan > 0);
  CHECK(run.result.endTime >= run.result.makespan);
}

TEST_CASE("a move without hops is done from a bar at the shared node", "[executor]") {
  const planning::Structure cube = unitCube();
  const planning::Plan plan =
      handPlan(cube, {move(cube, bar({0, 1, 1}, {1, 1, 1}), bar({1, 1, 1}, {2, 1, 1}), {{1, 1, 1}})});
  for (int k : {1, 2}) {
    const CheckedRun run = simulateChecked(plan, k, "window");
    requireGoodRun(run, plan);
    CHECK(loadedHops(run.result.trace) == 0);
  }
}

TEST_CASE("an element stored at a node and retrieved later", "[executor]") {
  const planning::Structure cube = unitCube();
  const Bar from = bar({0, 0, 1}, {0, 1, 1});
  const std::size_t e = elementAt(cube, from);
  planning::Move store = move(cube, from, Node{1, 0, 1}, {{0, 0, 1}, {1, 0, 1}});
  planning::Move retrieve{e, planning::BarType::side, Node{1, 0, 1}, bar({1, 0, 1}, {2, 0, 1}), {{1, 0, 1}}};
  const planning::Plan plan = handPlan(cube, {store, retrieve});
  for (const DispatchPolicyEntry& policy : dispatchPolicies()) {
    for (int k : {1, 3}) {
      const CheckedRun run = simulateChecked(plan, k, policy.name);
      requireGoodRun(run, plan);
      const SimSummary s = summarize(run.result, SimOptions{}, plan.moves.size());
      CHECK(s.actions[static_cast<std::size_t>(Action::store)].count == 1);
      CHECK(s.actions[static_cast<std::size_t>(Action::retrieve)].count == 1);
    }
  }
}

TEST_CASE("the summary counts the robots that carried an element", "[executor][summary]") {
  const planning::Structure cube = unitCube();
  const planning::Plan one = handPlan(cube, {oneHopMove(cube)});
  for (const DispatchPolicyEntry& policy : dispatchPolicies()) {
    INFO(policy.name);
    const CheckedRun run = simulateChecked(one, 3, policy.name);
    requireGoodRun(run, one);
    SimOptions options;
    options.robots = 3;
    const SimSummary s = summarize(run.result, options, one.moves.size());
    CHECK(s.robotsCarrying == 1);
    CHECK(toJson(s).at("robots_carrying") == 1);
  }
  // More robots than moves: each move is carried by one robot, so at most as many carry.
  const planning::Plan& plan = builtinPlan("G1", "G6");
  const CheckedRun run = simulateChecked(plan, 64, "critical-path");
  requireGoodRun(run, plan);
  std::vector<char> carried(64, 0);
  for (const TraceRow& r : run.result.trace) {
    if (r.action == Action::detach || r.action == Action::retrieve) carried.at(r.robot) = 1;
  }
  SimOptions options;
  options.robots = 64;
  const SimSummary s = summarize(run.result, options, plan.moves.size());
  CHECK(s.robotsCarrying == static_cast<std::size_t>(std::count(carried.begin(), carried.end(), 1)));
  CHECK(s.robotsCarrying >= 1);
  CHECK(s.robotsCarrying <= plan.moves.size());
}

TEST_CASE("every built-in pair, K in {1,2,4,8,16}, every policy: completes, checks and stays above the lower bound", "[executor][builtin]") {
  const std::vector<std::string> names = planning::builtinNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      const planning::Plan& plan = builtinPlan(names[i], names[j]);
      for (const DispatchPolicyEntry& policy : dispatchPolicies()) {
        for (int k : {1, 2, 4, 8, 16}) {
          INFO(names[i] << "->" << names[j] << " K=" << k << " " << policy.name);
          const CheckedRun run = simulateChecked(plan, k, policy.name);
          requireGoodRun(run, plan);
          requireWithinBound(run, plan, HingeTiming{});
        }
      }
    }
  }
}

TEST_CASE("with K = 1 loaded hops equal the plan's cost, and sequential and window run the moves in plan order",
          "[executor][builtin]") {
  for (const auto& [s, t] : std::vector<std::pair<std::string, std::string>>{{"G1", "G2"}, {"G2", "G6"}, {"G4", "G5"}}) {
    const planning::Plan& plan = builtinPlan(s, t);
    std::vector<std::size_t> planOrder;
    for (const planning::Move& m : plan.moves) planOrder.push_back(m.element);
    for (const DispatchPolicyEntry& policy : dispatchPolicies()) {
      INFO(s << "->" << t << " " << policy.name);
      const CheckedRun run = simulateChecked(plan, 1, policy.name);
      requireGoodRun(run, plan);
      CHECK(static_cast<long>(loadedHops(run.result.trace)) == plan.summary.cost);
      if (policy.name != "critical-path") CHECK(pickUpOrder(run.result.trace) == planOrder);
    }
  }
}

TEST_CASE("the window policy beats sequential on makespan for every built-in pair at K = 4", "[executor][builtin]") {
  const std::vector<std::string> names = planning::builtinNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      const planning::Plan& plan = builtinPlan(names[i], names[j]);
      const CheckedRun sequential = simulateChecked(plan, 4, "sequential");
      const CheckedRun window = simulateChecked(plan, 4, "window");
      INFO(names[i] << "->" << names[j] << ": sequential " << sequential.result.makespan << " s, window "
                    << window.result.makespan << " s");
      CHECK(window.result.makespan < sequential.result.makespan);
    }
  }
}

TEST_CASE("same plan, options and seed give the identical trace", "[executor][determinism]") {
  const planning::Plan& plan = builtinPlan("G1", "G3");
  for (std::uint64_t seed : {0u, 5u}) {
    const CheckedRun a = simulateChecked(plan, 8, "window", seed);
    const CheckedRun b = simulateChecked(plan, 8, "window", seed);
    CHECK(traceCsv(a.result.trace) == traceCsv(b.result.trace));
    CHECK(toJson(summarize(a.result, SimOptions{}, 0)) == toJson(summarize(b.result, SimOptions{}, 0)));
  }
}

TEST_CASE("property: random pairs x K in {1,3,8}, every policy", "[executor][property]") {
  std::mt19937_64 rng(2024);
  int pairs = 0;
  for (int attempt = 0; pairs < 60 && attempt < 400; ++attempt) {
    const auto [source, target] = randomPair(rng, attempt);
    const planning::PlanOutcome out = planning::plan(source, target);
    if (out.status != planning::PlanStatus::ok || out.plan.moves.empty()) continue;
    ++pairs;
    for (const DispatchPolicyEntry& policy : dispatchPolicies()) {
      for (int k : {1, 3, 8}) {
        INFO("attempt " << attempt << " K=" << k << " " << policy.name << " moves " << out.plan.moves.size());
        const CheckedRun run = simulateChecked(out.plan, k, policy.name, static_cast<std::uint64_t>(attempt));
        requireGoodRun(run, out.plan);
        requireWithinBound(run, out.plan, HingeTiming{});
        CHECK(run.result.bound.seconds == Approx(std::max(run.result.bound.criticalPath, run.result.bound.work / k)));
        if (k == 1) CHECK(static_cast<long>(loadedHops(run.result.trace)) == out.plan.summary.cost);
      }
    }
  }
  CHECK(pairs >= 50);
}

TEST_CASE("a random 1k-bar pair with K = 64, every policy: completes, its trace checks with durations", "[executor][large]") {
  const planning::PlanOutcome out =
      planning::plan(planning::generateRandomPolycube(100, 1), planning::generateRandomPolycube(100, 2));
  REQUIRE(out.status == planning::PlanStatus::ok);
  REQUIRE(out.plan.source.bars.size() > 1000);
  for (const DispatchPolicyEntry& policy : dispatchPolicies()) {
    INFO(policy.name);
    const CheckedRun run = simulateChecked(out.plan, 64, policy.name);
    requireGoodRun(run, out.plan);
    requireWithinBound(run, out.plan, HingeTiming{});
  }
}

TEST_CASE("misuse and bad input are exceptions", "[executor][errors]") {
  const planning::Plan& plan = builtinPlan("G2", "G3");
  SimOptions options;
  options.robots = 0;
  CHECK_THROWS_AS(simulate(plan, options), UsageError);
  options.robots = 2;
  options.timing.capacity = 0;
  CHECK_THROWS_AS(simulate(plan, options), DataError);
  options.timing = HingeTiming{};
  options.starts = StartPositions{std::nullopt};
  CHECK_THROWS_WITH(simulate(plan, options), Catch::Contains("name 1 robot(s), expected 2"));
  options.starts = StartPositions{bar({0, 0, 0}, {1, 0, 0}), bar({0, 0, 0}, {1, 0, 0})};
  CHECK_THROWS_WITH(simulate(plan, options), Catch::Contains("already taken by robot 0"));
  planning::Plan broken = plan;
  broken.summary.cost += 1;
  options.starts.reset();
  CHECK_THROWS_WITH(simulate(broken, options), Catch::Contains("the plan does not check"));
}

TEST_CASE("a robot starting on the bar to detach is sent out of the way", "[executor]") {
  const planning::Structure cube = unitCube();
  const Bar ground = bar({0, 0, 0}, {1, 0, 0});
  const planning::Plan plan = handPlan(cube, {move(cube, ground, bar({1, 0, 1}, {2, 0, 1}), {{1, 0, 0}, {1, 0, 1}})});
  SimOptions options;
  options.robots = 2;
  options.policy = findDispatchPolicy("window");
  options.starts = StartPositions{ground, bar({0, 1, 0}, {1, 1, 0})};
  const SimResult result = simulate(plan, options);
  INFO(result.reason);
  REQUIRE(result.status == SimStatus::completed);
  CHECK(checkTrace(result.trace, plan, options.timing).ok);
}
