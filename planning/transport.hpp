// Exact minimum-cost assignment when costs are hop distances in a graph, solved as a min-cost flow
// over the graph itself (primal-dual: Dijkstra potentials, then Dinic on zero-reduced-cost arcs),
// so no |S|x|T| cost matrix is ever built.
//   Transport t = transport(graph, supplyEnds, demandEnds);   // ends: node ids of each item's bar
//   if (t.feasible) for (auto [s, d] : t.pairs) ...            // min(|S|, |T|) pairs, t.cost total hops
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

struct Transport {
  bool feasible = true;  // false when some needed pair cannot be connected
  long cost = 0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (supply index, demand index), sorted
};

// Supplies and demands are bars given by their two end nodes; a pair's cost is the hop distance
// between their nearest ends over all bars of the graph.
Transport transport(const TrussGraph& graph, std::span<const std::array<std::size_t, 2>> supplies,
                    std::span<const std::array<std::size_t, 2>> demands);

}  // namespace trussmorph::planning
