// The truss as a Boost.Graph over a LatticeBox: per cell a 26-bit mask of its present bars (bit d:
// the bar (cell, d); bit 13 + d: the bar (cell - offset d, d)), so building a union of two
// structures is a mask copy plus bit sets, and a cell's out-edges visit only present bars. It is a
// BGL IncidenceGraph and VertexListGraph through graph_traits, the way boost/graph/grid_graph.hpp
// adapts an implicit lattice: vertices are cells, an edge is a (cell, step) pair.
//   GridGraph g(box, source.bars);  g.add(extraBar);
//   std::vector<int> hops = g.distances(startCells);            // -1 where unreachable
#pragma once

#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "planning/lattice_box.hpp"

namespace trussmorph::planning {

class GridGraph {
 public:
  static constexpr int unreachable = -1;

  explicit GridGraph(const LatticeBox& box) : box_(box), mask_(box.cells(), 0) {}
  // Every bar must have both ends inside the box's unpadded part.
  GridGraph(const LatticeBox& box, std::span<const Bar> bars);
  // Every bar between two nodes of the box's unpadded part: the plain 26-neighbour lattice.
  static GridGraph filled(const LatticeBox& box);

  const LatticeBox& box() const { return box_; }
  void add(std::size_t cell, std::size_t direction);
  void add(const Bar& bar) { add(box_.cell(bar.a), directionOf(bar)); }
  // The 26-bit mask of steps from `cell`: bit d forward along direction d, bit 13 + d backward.
  std::uint32_t steps(std::size_t cell) const { return mask_[cell]; }
  // The cell one step from `cell` (a bit of steps(cell)).
  std::size_t neighbour(std::size_t cell, std::size_t step) const {
    const std::ptrdiff_t off = step < kDirections ? box_.offset(step) : -box_.offset(step - kDirections);
    return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + off);
  }

  // Hop counts from the nearest of `from` (cells) to every cell; unreachable = -1.
  std::vector<int> distances(std::span<const std::size_t> from) const;

  // Boost.Graph's view: an edge is one present step out of a cell.
  struct Step {
    std::size_t cell = 0;
    std::uint32_t step = 0;
    bool operator==(const Step&) const = default;
  };
  // The present steps of one cell, in step order (bits from low to high).
  class StepIterator : public boost::iterator_facade<StepIterator, Step, std::forward_iterator_tag, Step> {
   public:
    StepIterator() = default;
    StepIterator(std::size_t cell, std::uint32_t rest) : cell_(cell), rest_(rest) {}

   private:
    friend class boost::iterator_core_access;
    Step dereference() const { return Step{cell_, static_cast<std::uint32_t>(__builtin_ctz(rest_))}; }
    void increment() { rest_ &= rest_ - 1; }
    bool equal(const StepIterator& other) const { return rest_ == other.rest_; }
    std::size_t cell_ = 0;
    std::uint32_t rest_ = 0;
  };
  using vertex_descriptor = std::size_t;
  using edge_descriptor = Step;
  using out_edge_iterator = StepIterator;
  using vertex_iterator = boost::counting_iterator<std::size_t>;
  using directed_category = boost::directed_tag;  // every bar is two steps, one from each end
  using edge_parallel_category = boost::disallow_parallel_edge_tag;
  struct traversal_category : boost::incidence_graph_tag, boost::vertex_list_graph_tag {};
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return std::numeric_limits<std::size_t>::max(); }

 private:
  LatticeBox box_;
  std::vector<std::uint32_t> mask_;
};

// Boost.Graph's free functions for GridGraph (found by argument-dependent lookup).
inline std::pair<GridGraph::StepIterator, GridGraph::StepIterator> out_edges(std::size_t cell, const GridGraph& g) {
  return {GridGraph::StepIterator(cell, g.steps(cell)), GridGraph::StepIterator(cell, 0)};
}
inline std::size_t out_degree(std::size_t cell, const GridGraph& g) {
  return static_cast<std::size_t>(__builtin_popcount(g.steps(cell)));
}
inline std::size_t source(const GridGraph::Step& e, const GridGraph&) { return e.cell; }
inline std::size_t target(const GridGraph::Step& e, const GridGraph& g) { return g.neighbour(e.cell, e.step); }
inline std::pair<GridGraph::vertex_iterator, GridGraph::vertex_iterator> vertices(const GridGraph& g) {
  return {GridGraph::vertex_iterator(0), GridGraph::vertex_iterator(g.box().cells())};
}
inline std::size_t num_vertices(const GridGraph& g) { return g.box().cells(); }

}  // namespace trussmorph::planning
