// The truss as a graph over a LatticeBox: per cell a 26-bit mask of its present bars (bit d: the
// bar (cell, d); bit 13 + d: the bar (cell - offset d, d)), so building a union of two structures
// is a mask copy plus bit sets, and walking a node's neighbours visits only present bars.
//   GridGraph g(box, source.bars);  g.add(extraBar);
//   std::vector<int> hops = g.distances(startCells);            // -1 where unreachable
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "planning/lattice_box.hpp"

namespace trussmorph::planning {

class GridGraph {
 public:
  static constexpr int unreachable = -1;

  explicit GridGraph(const LatticeBox& box) : box_(box), mask_(box.cells(), 0) {}
  // Every bar must have both ends inside the box's unpadded part.
  GridGraph(const LatticeBox& box, std::span<const Bar> bars);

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

  // Calls f(neighbour cell) for every present bar at `cell`.
  template <class F>
  void forEachNeighbour(std::size_t cell, F&& f) const {
    for (std::uint32_t m = mask_[cell]; m != 0; m &= m - 1) f(neighbour(cell, static_cast<std::size_t>(__builtin_ctz(m))));
  }

  // Hop counts from the nearest of `from` (cells) to every cell; unreachable = -1.
  std::vector<int> distances(std::span<const std::size_t> from) const;

 private:
  LatticeBox box_;
  std::vector<std::uint32_t> mask_;
};

}  // namespace trussmorph::planning
