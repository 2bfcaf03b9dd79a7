#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include <boost/range/iterator_range.hpp>

#include "agents/move_dependencies.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;
using namespace trussmorph::agents::testing;

namespace {

struct Graphs {
  std::vector<Task> tasks;
  MoveDependencies deps;
};

Graphs graphsOf(const planning::Plan& plan, bool structural = true) {
  const BarIndex index(plan);
  Graphs g{tasksFromPlan(plan, index), {}};
  g.deps = structural ? moveDependencies(g.tasks, liveStructure(index, plan)) : orderDependencies(g.tasks, index.size());
  return g;
}

// A linear extension of the graph, picking among the ready vertices at random (Kahn); the moves
// in the order picked.
std::vector<std::size_t> randomExtension(const MoveDependencies& deps, std::mt19937_64& rng) {
  const DependencyGraph& g = deps.graph;
  std::vector<std::size_t> indegree(boost::num_vertices(g), 0);
  for (const auto e : boost::make_iterator_range(boost::edges(g))) ++indegree[boost::target(e, g)];
  std::vector<std::size_t> ready;
  for (std::size_t v = 0; v < indegree.size(); ++v) {
    if (indegree[v] == 0) ready.push_back(v);
  }
  std::vector<std::size_t> moves;
  while (!ready.empty()) {
    const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, ready.size() - 1)(rng);
    const std::size_t v = ready[pick];
    ready.erase(ready.begin() + static_cast<std::ptrdiff_t>(pick));
    if (v < deps.moves) moves.push_back(v);
    for (const auto e : boost::make_iterator_range(boost::out_edges(v, g))) {
      if (--indegree[boost::target(e, g)] == 0) ready.push_back(boost::target(e, g));
    }
  }
  return moves;
}

planning::Plan reordered(const planning::Plan& plan, const std::vector<std::size_t>& order) {
  planning::Plan p = plan;
  p.moves.clear();
  for (std::size_t m : order) p.moves.push_back(plan.moves[m]);
  return p;
}

// Plans of random pairs (sim_fixtures.hpp's randomPair) with at least two moves.
std::vector<planning::Plan> randomPlans(int count) {
  std::mt19937_64 rng(77);
  std::vector<planning::Plan> plans;
  for (int attempt = 0; static_cast<int>(plans.size()) < count && attempt < 400; ++attempt) {
    const auto [source, target] = randomPair(rng, attempt);
    planning::PlanOutcome out = planning::plan(source, target);
    if (out.status == planning::PlanStatus::ok && out.plan.moves.size() >= 2) plans.push_back(std::move(out.plan));
  }
  return plans;
}

// Plain recompute: vertex j after i when i < j in plan order and they depend on each other
// (dependency()), or, with the structural rule, when i's epoch is before j's.
double plainCriticalPath(const Graphs& g, const std::vector<double>& seconds, bool structural) {
  const std::size_t n = g.tasks.size();
  std::vector<std::size_t> epoch(n, 0);
  for (std::size_t k = 0; k < g.deps.epochStart.size(); ++k) {
    for (std::size_t m = g.deps.epochStart[k]; m < n; ++m) epoch[m] = k;
  }
  std::vector<double> end(n, 0);
  double longest = 0;
  for (std::size_t j = 0; j < n; ++j) {
    double start = 0;
    for (std::size_t i = 0; i < j; ++i) {
      if (dependency(g.tasks[i], g.tasks[j]) || (structural && epoch[i] < epoch[j])) start = std::max(start, end[i]);
    }
    end[j] = start + seconds[j];
    longest = std::max(longest, end[j]);
  }
  return longest;
}

}  // namespace

TEST_CASE("the element and bar edges are exactly the pairs of moves that depend on each other", "[dependencies]") {
  std::vector<planning::Plan> plans = randomPlans(20);
  plans.push_back(builtinPlan("G1", "G4"));
  for (const planning::Plan& plan : plans) {
    const Graphs g = graphsOf(plan);
    std::set<std::pair<std::size_t, std::size_t>> edges;
    for (const auto e : boost::make_iterator_range(boost::edges(g.deps.graph))) {
      if (g.deps.graph[e].kind != DependencyEdge::Kind::structural) {
        edges.emplace(boost::source(e, g.deps.graph), boost::target(e, g.deps.graph));
      }
    }
    std::set<std::pair<std::size_t, std::size_t>> expected;
    for (std::size_t i = 0; i < g.tasks.size(); ++i) {
      for (std::size_t j = i + 1; j < g.tasks.size(); ++j) {
        if (dependency(g.tasks[i], g.tasks[j])) expected.emplace(i, j);
      }
    }
    CHECK(edges == expected);
  }
}

TEST_CASE("every random linear extension of the dependency graph is a plan that checks", "[dependencies][property]") {
  std::vector<planning::Plan> plans = randomPlans(40);
  for (const char* pair : {"G1-G4", "G2-G6", "G3-G5"}) {
    plans.push_back(builtinPlan(std::string(pair, 2), std::string(pair + 3, 2)));
  }
  std::mt19937_64 rng(5);
  std::size_t reordered_plans = 0;
  for (std::size_t p = 0; p < plans.size(); ++p) {
    const Graphs g = graphsOf(plans[p]);
    for (int round = 0; round < 20; ++round) {
      const std::vector<std::size_t> order = randomExtension(g.deps, rng);
      REQUIRE(order.size() == plans[p].moves.size());
      const planning::PlanCheck check = planning::checkPlan(reordered(plans[p], order));
      INFO("plan " << p << " round " << round << ": " << check.violation);
      REQUIRE(check.ok);
      reordered_plans += std::is_sorted(order.begin(), order.end()) ? 0 : 1;
    }
  }
  CHECK(reordered_plans > 400);  // most extensions are not the plan order itself
}

TEST_CASE("without the structural epochs some linear extension breaks the structure", "[dependencies][property]") {
  std::vector<planning::Plan> plans = randomPlans(40);
  plans.push_back(builtinPlan("G1", "G4"));
  std::mt19937_64 rng(6);
  std::size_t broken = 0;
  for (const planning::Plan& plan : plans) {
    const Graphs g = graphsOf(plan, false);
    REQUIRE(g.deps.epochStart.size() == 1);
    for (int round = 0; round < 20; ++round) {
      broken += planning::checkPlan(reordered(plan, randomExtension(g.deps, rng))).ok ? 0 : 1;
    }
  }
  CHECK(broken > 0);
}

TEST_CASE("the critical path equals a plain recompute over the plan order, with and without epochs", "[dependencies]") {
  std::vector<planning::Plan> plans = randomPlans(20);
  plans.push_back(builtinPlan("G1", "G4"));
  plans.push_back(builtinPlan("G2", "G5"));
  const HingeTiming timing;
  for (const planning::Plan& plan : plans) {
    const BarIndex index(plan);
    const Graphs g = graphsOf(plan);
    const std::vector<double> seconds = minimumSeconds(g.tasks, index, timing);
    for (bool structural : {false, true}) {
      const CriticalPath cp = criticalPath(g.deps, seconds, structural ? EdgeKinds::all : EdgeKinds::order);
      CHECK(cp.seconds == Approx(plainCriticalPath(g, seconds, structural)));
      double along = 0;
      for (std::size_t m : cp.moves) along += seconds[m];
      CHECK(along == Approx(cp.seconds));
      CHECK(std::is_sorted(cp.moves.begin(), cp.moves.end()));
    }
  }
}

TEST_CASE("built-in pairs split into epochs of several moves, so moves may overlap", "[dependencies]") {
  const planning::Plan& plan = builtinPlan("G1", "G4");
  const Graphs g = graphsOf(plan);
  INFO("epochs " << g.deps.epochStart.size() << " of " << plan.moves.size() << " moves");
  CHECK(g.deps.epochStart.size() * 2 < plan.moves.size());
  CHECK(g.deps.epochStart.front() == 0);
  CHECK(std::is_sorted(g.deps.epochStart.begin(), g.deps.epochStart.end()));
}

TEST_CASE("a move's minimum duration counts its fixed actions and translates", "[dependencies]") {
  const planning::Structure cube = unitCube();
  const planning::Plan plan = handPlan(cube, {oneHopMove(cube)});
  const BarIndex index(plan);
  const HingeTiming timing;
  const std::vector<double> s = minimumSeconds(tasksFromPlan(plan, index), index, timing);
  REQUIRE(s.size() == 1);
  CHECK(s[0] == Approx(timing.grip_s + timing.detach_s + timing.translateSeconds(bar({0, 0, 1}, {1, 0, 1})) +
                       timing.attach_s));
}
