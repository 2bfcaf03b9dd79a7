// The truss as a graph over a fixed set of bar locations (a Boost.Graph through present(mask)): nodes, hop distances, paths, bridges.
// A `present` mask (one char per bar, empty = all present) selects the bars that exist right now.
//   TrussGraph g(unionOfSourceAndTarget);  auto d = g.distances({g.nodeId(n).value()});
//   auto path = g.shortestPath(fromNodes, toNodes, present);   // node ids, or nullopt
//   TrussSearch search(g);  search.run(fromNodes, present, toNodes);   // reused buffers, stops early
#pragma once

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

// One arc of a TrussGraph: a bar seen from one of its ends.
struct TrussArc {
  std::size_t to = 0;   // the node at the bar's other end
  std::size_t bar = 0;
};

// The present bars of a TrussGraph (an empty mask: every bar) as a Boost.Graph IncidenceGraph,
// adapted through graph_traits the way boost/graph/grid_graph.hpp adapts an implicit graph: nodes
// are vertices, an edge is (node, index into the graph's arc array), and a node's out-edges are its
// arcs whose bar is present, in bar-id order.
class PresentTruss {
 public:
  struct Edge {
    std::size_t from = 0;
    std::size_t arc = 0;
    bool operator==(const Edge&) const = default;
  };
  using vertex_descriptor = std::size_t;
  using edge_descriptor = Edge;
  using directed_category = boost::directed_tag;
  using edge_parallel_category = boost::disallow_parallel_edge_tag;
  struct traversal_category : boost::incidence_graph_tag {};
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return std::numeric_limits<std::size_t>::max(); }

  class out_edge_iterator
      : public boost::iterator_facade<out_edge_iterator, Edge, std::forward_iterator_tag, Edge> {
   public:
    out_edge_iterator() = default;
    out_edge_iterator(const PresentTruss* view, std::size_t from, std::size_t arc, std::size_t end)
        : view_(view), from_(from), arc_(arc), end_(end) {
      skip();
    }

   private:
    friend class boost::iterator_core_access;
    Edge dereference() const { return Edge{from_, arc_}; }
    void increment() {
      ++arc_;
      skip();
    }
    bool equal(const out_edge_iterator& other) const { return arc_ == other.arc_; }
    void skip() {
      while (arc_ != end_ && !view_->isPresent(view_->arcs_[arc_].bar)) ++arc_;
    }
    const PresentTruss* view_ = nullptr;
    std::size_t from_ = 0;
    std::size_t arc_ = 0;
    std::size_t end_ = 0;
  };

  PresentTruss(const std::size_t* firstArc, const TrussArc* arcs, std::span<const char> present)
      : firstArc_(firstArc), arcs_(arcs), present_(present.empty() ? nullptr : present.data()) {}
  bool isPresent(std::size_t bar) const { return present_ == nullptr || present_[bar] != 0; }
  std::size_t to(const Edge& e) const { return arcs_[e.arc].to; }
  std::pair<out_edge_iterator, out_edge_iterator> arcsOf(std::size_t node) const {
    return {out_edge_iterator(this, node, firstArc_[node], firstArc_[node + 1]),
            out_edge_iterator(this, node, firstArc_[node + 1], firstArc_[node + 1])};
  }

 private:
  const std::size_t* firstArc_;
  const TrussArc* arcs_;
  const char* present_;  // nullptr: every bar
};

// Boost.Graph's free functions for PresentTruss (found by argument-dependent lookup).
inline std::pair<PresentTruss::out_edge_iterator, PresentTruss::out_edge_iterator> out_edges(std::size_t node,
                                                                                            const PresentTruss& g) {
  return g.arcsOf(node);
}
inline std::size_t source(const PresentTruss::Edge& e, const PresentTruss&) { return e.from; }
inline std::size_t target(const PresentTruss::Edge& e, const PresentTruss& g) { return g.to(e); }
inline std::size_t out_degree(std::size_t node, const PresentTruss& g) {
  const auto [first, last] = g.arcsOf(node);
  return static_cast<std::size_t>(std::distance(first, last));
}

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
  // The arcs of a node (one per incident bar, by bar id), and the Boost.Graph view of the present bars.
  std::span<const TrussArc> arcs(std::size_t node) const {
    return std::span(arcs_).subspan(firstArc_[node], firstArc_[node + 1] - firstArc_[node]);
  }
  PresentTruss present(std::span<const char> mask) const { return PresentTruss(firstArc_.data(), arcs_.data(), mask); }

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
  // The arcs of node n are arcs_[firstArc_[n] .. firstArc_[n + 1]).
  std::vector<std::size_t> firstArc_;
  std::vector<TrussArc> arcs_;
};

// Breadth-first search over a TrussGraph that keeps its buffers between runs (a run costs the
// nodes it reaches, not the whole graph) and can stop as soon as its goal is settled. The search
// order, and so every distance, parent and path, is that of boost::breadth_first_visit over
// present(mask) from the sources sorted by node id; the tests check it against that. It stays a
// hand-written kernel: the move order runs it thousands of times, and BGL's visit costs 1.5x the
// instructions (docs/decisions.md, "#9 graph layer").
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
