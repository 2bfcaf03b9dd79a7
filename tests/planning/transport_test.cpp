#include <catch2/catch.hpp>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/successive_shortest_path_nonnegative_weights.hpp>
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

// Boost.Graph's min-cost max-flow on the same transport as an explicit network: source -> each
// supply bar -> its two end cells -> along the bars (each way, cost 1 per hop, unbounded) -> the
// end cells of each demand bar -> the demand bar -> sink; unit capacities elsewhere. Returns
// (units sent, their cost). Costs are doubles: Boost adds each vertex's Dijkstra distance to its
// potential, and a vertex the source cannot reach (in a component with no supply left) has
// distance numeric_limits<Cost>::max(), so with integer costs the second such round overflows
// (undefined; UBSan stops there). With doubles it goes to +inf, which nothing reads again (a
// vertex cut off from the source stays cut off), and every cost that matters is a small integer,
// exact in a double.
std::pair<long, long> boostMinCostFlow(const GridGraph& grid, const std::vector<std::array<std::size_t, 2>>& supplies,
                                       const std::vector<std::array<std::size_t, 2>>& demands) {
  using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
  using Network = boost::adjacency_list<
      boost::vecS, boost::vecS, boost::directedS, boost::no_property,
      boost::property<boost::edge_capacity_t, long,
                      boost::property<boost::edge_residual_capacity_t, long,
                                      boost::property<boost::edge_reverse_t, Traits::edge_descriptor,
                                                      boost::property<boost::edge_weight_t, double>>>>>;
  const std::size_t cells = num_vertices(grid);
  const std::size_t source = cells + supplies.size() + demands.size();
  const std::size_t sink = source + 1;
  Network net(sink + 1);
  auto capacity = get(boost::edge_capacity, net);
  auto reverse = get(boost::edge_reverse, net);
  auto weight = get(boost::edge_weight, net);
  auto arc = [&](std::size_t u, std::size_t v, long cap, double cost) {
    const auto e = add_edge(u, v, net).first;
    const auto back = add_edge(v, u, net).first;
    capacity[e] = cap, capacity[back] = 0;
    weight[e] = cost, weight[back] = -cost;
    reverse[e] = back, reverse[back] = e;
  };
  const long unbounded = static_cast<long>(supplies.size() + demands.size());
  for (std::size_t c = 0; c < cells; ++c) {
    for (const auto& step : boost::make_iterator_range(out_edges(c, grid))) arc(c, target(step, grid), unbounded, 1);
  }
  for (std::size_t i = 0; i < supplies.size(); ++i) {
    arc(source, cells + i, 1, 0);
    for (std::size_t end : supplies[i]) arc(cells + i, end, 1, 0);
  }
  for (std::size_t j = 0; j < demands.size(); ++j) {
    const std::size_t item = cells + supplies.size() + j;
    for (std::size_t end : demands[j]) arc(end, item, 1, 0);
    arc(item, sink, 1, 0);
  }
  boost::successive_shortest_path_nonnegative_weights(net, source, sink);
  auto residual = get(boost::edge_residual_capacity, net);
  long sent = 0;
  for (const auto& e : boost::make_iterator_range(out_edges(source, net))) sent += capacity[e] - residual[e];
  double cost = 0;
  for (const auto& e : boost::make_iterator_range(edges(net))) {
    if (capacity[e] > 0) cost += weight[e] * static_cast<double>(capacity[e] - residual[e]);
  }
  return {sent, static_cast<long>(cost)};
}

}  // namespace

TEST_CASE("the graph transport agrees with Boost.Graph's successive shortest paths on larger random instances") {
  std::mt19937_64 rng(71);
  int infeasible = 0;
  int costly = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Structure s = testing::randomBarStructure(rng, 20 + static_cast<int>(rng() % 60), 5, trial % 2 == 0);
    if (trial % 4 == 0) {  // a second, separate component: some pairs cannot be joined
      const Structure other = testing::randomBarStructure(rng, 5 + static_cast<int>(rng() % 10), 2);
      for (const Bar& b : other.bars) s.bars.push_back(*makeBar({b.a.x + 8, b.a.y, b.a.z}, {b.b.x + 8, b.b.y, b.b.z}));
    }
    const LatticeBox box = LatticeBox::around(s.bars);
    const GridGraph graph(box, s.bars);
    std::vector<std::array<std::size_t, 2>> supplies, demands;
    for (const Bar& b : s.bars) {
      const auto role = rng() % 5;  // 2 in 5 supplies, 2 in 5 demands, the rest stay
      if (role < 2) supplies.push_back({box.cell(b.a), box.cell(b.b)});
      if (role >= 2 && role < 4) demands.push_back({box.cell(b.a), box.cell(b.b)});
    }
    const long need = static_cast<long>(std::min(supplies.size(), demands.size()));
    const auto [sent, cost] = boostMinCostFlow(graph, supplies, demands);
    TransportSolver solver(box);
    const Transport t = solver.solve(graph, supplies, demands);
    INFO("trial " << trial << ": " << supplies.size() << " x " << demands.size() << ", Boost.Graph sends " << sent);
    if (sent < need) {
      REQUIRE(t.status == TransportStatus::infeasible);
      ++infeasible;
      continue;
    }
    REQUIRE(t.status == TransportStatus::optimal);
    REQUIRE(t.cost == cost);
    REQUIRE(t.pairs.size() == static_cast<std::size_t>(need));
    costly += cost >= 5 ? 1 : 0;
  }
  REQUIRE(infeasible >= 3);
  REQUIRE(costly >= 20);
}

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
