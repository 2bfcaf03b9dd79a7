#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "brute_force_matcher.hpp"
#include "planning/transport.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

TEST_CASE("the graph transport finds the optimal assignment of an independent exhaustive search") {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const Structure s = testing::randomBarStructure(rng, 6 + static_cast<int>(rng() % 14), 3, trial % 3 == 0);
    const TrussGraph graph(s.bars);
    std::vector<std::array<std::size_t, 2>> supplies, demands;
    for (std::size_t b = 0; b < s.bars.size(); ++b) {
      const auto [p, q] = graph.ends(b);
      (rng() % 2 ? supplies : demands).push_back({p, q});
    }
    if (supplies.size() > 9 && demands.size() > 9) supplies.resize(9);
    std::vector<std::vector<long>> cost(supplies.size(), std::vector<long>(demands.size()));
    for (std::size_t i = 0; i < supplies.size(); ++i) {
      const std::vector<int> d = graph.distances(supplies[i]);
      for (std::size_t j = 0; j < demands.size(); ++j) cost[i][j] = std::min(d[demands[j][0]], d[demands[j][1]]);
    }
    const Transport t = transport(graph, supplies, demands);
    INFO("trial " << trial << ": " << supplies.size() << " x " << demands.size());
    REQUIRE(t.feasible);
    REQUIRE(t.pairs.size() == std::min(supplies.size(), demands.size()));
    if (!supplies.empty() && !demands.empty()) REQUIRE(t.cost == testing::subsetAssignment(cost));
    std::set<std::size_t> usedSupplies, usedDemands;
    long sum = 0;
    for (const auto& [i, j] : t.pairs) {
      REQUIRE(usedSupplies.insert(i).second);
      REQUIRE(usedDemands.insert(j).second);
      sum += cost[i][j];
    }
    REQUIRE(sum == t.cost);
  }
}

TEST_CASE("the graph transport reports an unreachable demand as infeasible") {
  const Structure s{"two islands", {*makeBar({0, 0, 0}, {1, 0, 0}), *makeBar({5, 0, 0}, {6, 0, 0})}};
  const TrussGraph graph(s.bars);
  const std::array<std::size_t, 2> left{*graph.nodeId({0, 0, 0}), *graph.nodeId({1, 0, 0})};
  const std::array<std::size_t, 2> right{*graph.nodeId({5, 0, 0}), *graph.nodeId({6, 0, 0})};
  REQUIRE_FALSE(transport(graph, std::vector{left}, std::vector{right}).feasible);
}
