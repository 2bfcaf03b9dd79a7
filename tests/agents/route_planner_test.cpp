#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "agents/robot.hpp"
#include "agents/route_planner.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph::agents;
using trussmorph::planning::Bar;
using trussmorph::planning::Node;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The route graph rebuilt from the rules, without the planner: a translate joins a bar's two
// ends; a step joins two bars meeting at a node when the hinge reaches from one to the other.
struct ReferenceGraph {
  struct Edge {
    std::size_t u, v;
    double seconds;
  };
  std::vector<Edge> edges;

  static std::size_t state(std::size_t bar, int end) { return 2 * bar + static_cast<std::size_t>(end); }

  ReferenceGraph(const BarIndex& index, const HingeTiming& timing) {
    for (std::size_t b = 0; b < index.size(); ++b) edges.push_back({state(b, 0), state(b, 1), timing.translateSeconds(index.bar(b))});
    for (std::size_t i = 0; i < index.size(); ++i) {
      for (std::size_t j = i + 1; j < index.size(); ++j) {
        const Bar& first = index.bar(i);
        const Bar& second = index.bar(j);
        for (int e = 0; e < 2; ++e) {
          const Node& node = e == 0 ? first.a : first.b;
          if (second.a != node && second.b != node) continue;
          if (!hingeReaches(first, second, node)) continue;
          edges.push_back({state(i, e), state(j, second.a == node ? 0 : 1),
                           timing.grip_s + timing.release_s + timing.swingSeconds(kMaxHingeDeg - angleAtNodeDeg(first, second, node))});
        }
      }
    }
  }

  // The seconds of the cheapest arc between two states, infinite when there is none.
  double arc(std::size_t a, std::size_t b) const {
    double best = kInfinity;
    for (const Edge& e : edges) {
      if ((e.u == a && e.v == b) || (e.u == b && e.v == a)) best = std::min(best, e.seconds);
    }
    return best;
  }

  // Bellman-Ford from every usable source over usable states.
  std::vector<double> distances(std::size_t states, const std::vector<std::size_t>& sources,
                                const std::vector<char>& usable) const {
    std::vector<double> d(states, kInfinity);
    for (std::size_t s : sources) {
      if (usable[s]) d[s] = 0;
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (const Edge& e : edges) {
        if (!usable[e.u] || !usable[e.v]) continue;
        for (const auto& [from, to] : {std::pair{e.u, e.v}, std::pair{e.v, e.u}}) {
          if (d[from] + e.seconds < d[to] - 1e-12) d[to] = d[from] + e.seconds, changed = true;
        }
      }
    }
    return d;
  }
};

}  // namespace

TEST_CASE("the route planner finds the cheapest route of an independent Bellman-Ford, over usable states, to a goal",
          "[routes]") {
  const HingeTiming timing;
  std::mt19937_64 rng(17);
  int routed = 0;
  int unreachable = 0;
  for (const auto& [from, to] : {std::pair{"G1", "G2"}, std::pair{"G3", "G5"}, std::pair{"G4", "G6"}}) {
    const BarIndex index(testing::builtinPlan(from, to));
    const RoutePlanner routes(index, timing);
    const ReferenceGraph reference(index, timing);
    const std::size_t states = 2 * index.size();
    for (int trial = 0; trial < 60; ++trial) {
      INFO(from << " -> " << to << ", trial " << trial);
      std::vector<char> usableBar(index.size());
      for (auto& u : usableBar) u = rng() % 10 < 8;
      std::vector<char> usable(states);
      for (std::size_t s = 0; s < states; ++s) usable[s] = usableBar[s / 2];
      std::vector<char> isGoal(states, 0);
      std::vector<double> extra(states, 0.0);
      for (int g = 0; g < 1 + static_cast<int>(rng() % 4); ++g) {
        const std::size_t s = rng() % states;
        isGoal[s] = 1;
        extra[s] = (rng() % 2) * 0.5 * static_cast<double>(rng() % 20);
      }
      std::vector<std::size_t> sourceStates;
      std::vector<RouteState> sources;
      for (int k = 0; k < 1 + static_cast<int>(rng() % 3); ++k) {
        const std::size_t s = rng() % states;
        if (std::find(sourceStates.begin(), sourceStates.end(), s) != sourceStates.end()) continue;
        sourceStates.push_back(s);
        sources.push_back(RouteState{s / 2, static_cast<int>(s % 2)});
      }
      const std::vector<double> d = reference.distances(states, sourceStates, usable);
      double expected = kInfinity;
      for (std::size_t s = 0; s < states; ++s) {
        if (isGoal[s] && usable[s]) expected = std::min(expected, d[s] + extra[s]);
      }
      const auto state = [](const RouteState& r) { return ReferenceGraph::state(r.bar, r.end); };
      const std::optional<Route> route = routes.shortest(
          sources, [&](const RouteState& r) { return usable[state(r)] != 0; },
          [&](const RouteState& r) { return isGoal[state(r)] != 0; }, [&](const RouteState& r) { return extra[state(r)]; });
      if (expected == kInfinity) {
        REQUIRE_FALSE(route);
        ++unreachable;
        continue;
      }
      REQUIRE(route);
      REQUIRE(std::find(sourceStates.begin(), sourceStates.end(), state(route->front())) != sourceStates.end());
      REQUIRE(isGoal[state(route->back())]);
      double seconds = extra[state(route->back())];
      for (std::size_t i = 0; i < route->size(); ++i) {
        REQUIRE(usable[state((*route)[i])]);
        if (i > 0) seconds += reference.arc(state((*route)[i - 1]), state((*route)[i]));
      }
      REQUIRE(seconds == Approx(expected).epsilon(1e-12));
      ++routed;
    }
  }
  REQUIRE(routed >= 60);
  REQUIRE(unreachable >= 5);
}

TEST_CASE("the route planner skips unusable sources and finds nothing when none is usable", "[routes]") {
  const HingeTiming timing;
  const BarIndex index(testing::builtinPlan("G1", "G2"));
  const RoutePlanner routes(index, timing);
  const RouteState sources[] = {{0, 0}, {1, 1}};
  const auto anywhere = [](const RouteState&) { return true; };
  REQUIRE_FALSE(routes.shortest(sources, [](const RouteState&) { return false; }, anywhere));
  const auto route = routes.shortest(sources, [](const RouteState& s) { return s.bar == 1; }, anywhere);
  REQUIRE(route);
  REQUIRE(*route == Route{{1, 1}});
}
