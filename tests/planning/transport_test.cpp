#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "brute_force_matcher.hpp"
#include "planning/transport.hpp"
#include "planning/truss_graph.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

namespace {

struct Problem {
  Structure structure;
  std::vector<std::array<std::size_t, 2>> supplies, demands;  // cells
  std::vector<std::vector<long>> cost;                         // by an independent BFS
};

// Random bars split at random into supplies and demands; pair costs from TrussGraph's BFS.
Problem randomProblem(std::mt19937_64& rng, int trial) {
  Problem p{testing::randomBarStructure(rng, 6 + static_cast<int>(rng() % 14), 3, trial % 3 == 0), {}, {}, {}};
  const TrussGraph graph(p.structure.bars);
  const LatticeBox box = LatticeBox::around(p.structure.bars);
  std::vector<std::array<std::size_t, 2>> supplyNodes, demandNodes;
  for (std::size_t b = 0; b < p.structure.bars.size(); ++b) {
    const auto [u, v] = graph.ends(b);
    const Bar& bar = p.structure.bars[b];
    const bool supply = rng() % 2;
    (supply ? supplyNodes : demandNodes).push_back({u, v});
    (supply ? p.supplies : p.demands).push_back({box.cell(bar.a), box.cell(bar.b)});
  }
  if (p.supplies.size() > 9 && p.demands.size() > 9) p.supplies.resize(9), supplyNodes.resize(9);
  p.cost.assign(p.supplies.size(), std::vector<long>(p.demands.size()));
  for (std::size_t i = 0; i < supplyNodes.size(); ++i) {
    const std::vector<int> d = graph.distances(supplyNodes[i]);
    for (std::size_t j = 0; j < demandNodes.size(); ++j) {
      p.cost[i][j] = std::min(d[demandNodes[j][0]], d[demandNodes[j][1]]);
    }
  }
  return p;
}

}  // namespace

TEST_CASE("the graph transport finds the optimal assignment of an independent exhaustive search") {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    const Problem p = randomProblem(rng, trial);
    const LatticeBox box = LatticeBox::around(p.structure.bars);
    const GridGraph graph(box, p.structure.bars);
    TransportSolver solver(box);
    const Transport t = solver.solve(graph, p.supplies, p.demands);
    INFO("trial " << trial << ": " << p.supplies.size() << " x " << p.demands.size());
    REQUIRE(t.status == TransportStatus::optimal);
    REQUIRE(t.pairs.size() == std::min(p.supplies.size(), p.demands.size()));
    if (!p.supplies.empty() && !p.demands.empty()) REQUIRE(t.cost == testing::subsetAssignment(p.cost));
    std::set<std::size_t> usedSupplies, usedDemands;
    long sum = 0;
    for (const auto& [i, j] : t.pairs) {
      REQUIRE(usedSupplies.insert(i).second);
      REQUIRE(usedDemands.insert(j).second);
      sum += p.cost[i][j];
    }
    REQUIRE(sum == t.cost);
    // The same solver, reused, gives the same answer (its buffers are reset after each solve).
    REQUIRE(solver.solve(graph, p.supplies, p.demands).pairs == t.pairs);
  }
}

TEST_CASE("the graph transport gives up exactly when the optimum exceeds its budget") {
  std::mt19937_64 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Problem p = randomProblem(rng, trial);
    if (p.supplies.empty() || p.demands.empty()) continue;
    const long optimum = testing::subsetAssignment(p.cost);
    if (optimum == 0) continue;
    const LatticeBox box = LatticeBox::around(p.structure.bars);
    const GridGraph graph(box, p.structure.bars);
    TransportSolver solver(box);
    INFO("trial " << trial << ", optimum " << optimum);
    REQUIRE(solver.solve(graph, p.supplies, p.demands, optimum - 1).status == TransportStatus::abandoned);
    const Transport atBudget = solver.solve(graph, p.supplies, p.demands, optimum);
    REQUIRE(atBudget.status == TransportStatus::optimal);
    REQUIRE(atBudget.cost == optimum);
    ++checked;
  }
  REQUIRE(checked >= 80);
}

TEST_CASE("the graph transport reports an unreachable demand as infeasible") {
  const std::vector<Bar> bars{*makeBar({0, 0, 0}, {1, 0, 0}), *makeBar({5, 0, 0}, {6, 0, 0})};
  const LatticeBox box = LatticeBox::around(bars);
  const GridGraph graph(box, bars);
  const std::array<std::size_t, 2> left{box.cell({0, 0, 0}), box.cell({1, 0, 0})};
  const std::array<std::size_t, 2> right{box.cell({5, 0, 0}), box.cell({6, 0, 0})};
  TransportSolver solver(box);
  REQUIRE(solver.solve(graph, std::vector{left}, std::vector{right}).status == TransportStatus::infeasible);
}
