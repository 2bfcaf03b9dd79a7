// A dense box of lattice nodes: every node in it has a cell index, and every bar whose lower end
// is in it has a (cell, direction) key, so per-node and per-bar tables are plain arrays.
//   LatticeBox box = LatticeBox::around(structure.bars);      // one cell of padding all round
//   std::size_t c = box.cell(bar.a);  int d = directionOf(bar);  std::size_t other = c + box.offset(d);
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

// The 13 neighbour offsets that are lexicographically positive. A bar (a, b) with a < b goes from
// a along exactly one of them; the other 13 neighbours are their negatives.
inline constexpr std::size_t kDirections = 13;
extern const std::array<Node, kDirections> kDirectionOffsets;

// Index into kDirectionOffsets of b - a.
std::size_t directionOf(const Bar& bar);
BarType typeOfDirection(std::size_t direction);

// The most cells a box may have (docs/formats.md): a few hundred bytes of tables per cell.
inline constexpr std::size_t kMaxBoxCells = std::size_t{1} << 24;

class LatticeBox {
 public:
  LatticeBox() = default;
  // The nodes from lo to hi inclusive, plus one cell of padding on every side, so that every
  // neighbour of a node inside [lo, hi] has a cell too. Throws DataError when that is more than
  // kMaxBoxCells cells (lo and hi within +-kCoordinateLimit).
  LatticeBox(Node lo, Node hi);
  // The smallest such box holding every end of `bars` (which must not be empty).
  static LatticeBox around(std::span<const Bar> bars);

  std::size_t cells() const { return static_cast<std::size_t>(size_.x) * size_.y * size_.z; }
  bool contains(const Node& n) const;  // inside the padded box
  std::size_t cell(const Node& n) const {
    return (static_cast<std::size_t>(n.z - origin_.z) * size_.y + static_cast<std::size_t>(n.y - origin_.y)) *
               size_.x +
           static_cast<std::size_t>(n.x - origin_.x);
  }
  Node node(std::size_t cell) const;
  // Cell difference of one step along direction d (add it for +d, subtract it for -d).
  std::ptrdiff_t offset(std::size_t direction) const { return offsets_[direction]; }
  const Node& origin() const { return origin_; }  // the padded corner
  const Node& size() const { return size_; }      // padded
  Node lo() const { return Node{origin_.x + 1, origin_.y + 1, origin_.z + 1}; }  // unpadded corners
  Node hi() const { return Node{origin_.x + size_.x - 2, origin_.y + size_.y - 2, origin_.z + size_.z - 2}; }

 private:
  Node origin_{};  // lo minus the padding
  Node size_{};
  std::array<std::ptrdiff_t, kDirections> offsets_{};
};

}  // namespace trussmorph::planning
