// The truss as a graph over a fixed set of bar locations: nodes, hop distances, paths, bridges.
// A `present` mask (one char per bar, empty = all present) selects the bars that exist right now.
//   TrussGraph g(unionOfSourceAndTarget);  auto d = g.distances({g.nodeId(n).value()});
//   auto path = g.shortestPath(fromNodes, toNodes, present);   // node ids, or nullopt
//   TrussSearch search(g);  search.run(fromNodes, present, toNodes);   // reused buffers, stops early
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

class TrussGraph {
 public:
  static constexpr int unreachable = -1;

  // Bar i of the graph is bars[i]; the bars must be distinct.
  explicit TrussGraph(std::span<const Bar> bars);

  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t barCount() const { return bars_.size(); }
  std::optional<std::size_t> nodeId(const Node& node) const;
  const Node& node(std::size_t id) const { return nodes_[id]; }
  const Bar& bar(std::size_t id) const { return bars_[id]; }
  std::pair<std::size_t, std::size_t> ends(std::size_t bar) const { return ends_[bar]; }
  // (neighbour node, bar id) pairs of a node, over all bars, in bar order.
  std::span<const std::pair<std::size_t, std::size_t>> incident(std::size_t node) const {
    return std::span(adjacency_).subspan(offsets_[node], offsets_[node + 1] - offsets_[node]);
  }

  // Hop counts from the nearest of `from` to every node through present bars; unreachable = -1.
  std::vector<int> distances(std::span<const std::size_t> from, std::span<const char> present = {}) const;
  // A shortest node path from any of `from` to any of `to` through present bars, ties broken by
  // node id so the result is deterministic; nullopt when none exists.
  std::optional<std::vector<std::size_t>> shortestPath(std::span<const std::size_t> from,
                                                        std::span<const std::size_t> to,
                                                        std::span<const char> present = {}) const;
  // One char per bar: 1 when the bar is present and removing it splits the present bars in two.
  std::vector<char> bridges(std::span<const char> present) const;

 private:
  std::vector<Bar> bars_;
  std::vector<Node> nodes_;
  std::unordered_map<Node, std::size_t, NodeHash> ids_;
  std::vector<std::pair<std::size_t, std::size_t>> ends_;
  // Compressed adjacency: the incident (neighbour, bar) pairs of node n are
  // adjacency_[offsets_[n] .. offsets_[n + 1]).
  std::vector<std::size_t> offsets_;
  std::vector<std::pair<std::size_t, std::size_t>> adjacency_;
};

// Breadth-first search over a TrussGraph that keeps its buffers between runs (a run costs the
// nodes it reaches, not the whole graph) and can stop as soon as its goal is settled. The search
// order, and so every distance, parent and path, is that of a plain multi-source BFS that queues
// the sources by node id and scans each node's bars in incident() order.
class TrussSearch {
 public:
  static constexpr int unlimited = std::numeric_limits<int>::max();

  explicit TrussSearch(const TrussGraph& graph);

  // Searches from `from` through present bars (empty = all). With `to` non-empty, stops once the
  // nearest node of `to` is settled (every node up to its distance is then reached); without, or
  // when none is reachable, reaches everything within `maxHops` hops.
  void run(std::span<const std::size_t> from, std::span<const char> present, std::span<const std::size_t> to = {},
           int maxHops = unlimited);

  // Hop count of a node reached by the last run; TrussGraph::unreachable otherwise.
  int distance(std::size_t node) const { return dist_[node]; }
  // The nearest node of the last run's `to` (ties by node id), or nullopt when none was reached.
  std::optional<std::size_t> nearest() const { return nearest_; }
  // The BFS-tree path of the last run from a source to `node`, which the run reached.
  std::vector<std::size_t> pathTo(std::size_t node) const;

 private:
  const TrussGraph* graph_;
  std::vector<int> dist_;
  std::vector<std::size_t> parent_;
  std::vector<char> goal_;
  std::vector<std::size_t> queue_;  // every node reached by the last run, in visiting order
  std::optional<std::size_t> nearest_;
};

}  // namespace trussmorph::planning
