// The truss as a graph over a fixed set of bar locations: nodes, hop distances, paths, bridges.
// A `present` mask (one char per bar, empty = all present) selects the bars that exist right now.
//   TrussGraph g(unionOfSourceAndTarget);  auto d = g.distances({g.nodeId(n).value()});
//   auto path = g.shortestPath(fromNodes, toNodes, present);   // node ids, or nullopt
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

class TrussGraph {
 public:
  static constexpr int unreachable = -1;

  // Bar i of the graph is bars[i]; the bars must be distinct.
  explicit TrussGraph(std::span<const Bar> bars);
  ~TrussGraph();
  TrussGraph(TrussGraph&&) noexcept;
  TrussGraph& operator=(TrussGraph&&) noexcept;

  std::size_t nodeCount() const;
  std::size_t barCount() const;
  std::optional<std::size_t> nodeId(const Node& node) const;
  const Node& node(std::size_t id) const;
  const Bar& bar(std::size_t id) const;
  std::pair<std::size_t, std::size_t> ends(std::size_t bar) const;
  // (neighbour node, bar id) pairs of a node, over all bars.
  std::span<const std::pair<std::size_t, std::size_t>> incident(std::size_t node) const;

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
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trussmorph::planning
