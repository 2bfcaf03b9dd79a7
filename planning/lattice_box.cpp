#include "planning/lattice_box.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace trussmorph::planning {

const std::array<Node, kDirections> kDirectionOffsets{{
    {0, 0, 1}, {0, 1, -1}, {0, 1, 0}, {0, 1, 1}, {1, -1, -1}, {1, -1, 0}, {1, -1, 1},
    {1, 0, -1}, {1, 0, 0}, {1, 0, 1}, {1, 1, -1}, {1, 1, 0}, {1, 1, 1},
}};

std::size_t directionOf(const Bar& bar) {
  const Node d{bar.b.x - bar.a.x, bar.b.y - bar.a.y, bar.b.z - bar.a.z};
  // kDirectionOffsets is sorted, and a bar's offset is one of them (a < b, neighbours).
  const auto it = std::lower_bound(kDirectionOffsets.begin(), kDirectionOffsets.end(), d);
  if (it == kDirectionOffsets.end() || *it != d) throw std::invalid_argument("directionOf: not a bar " + toString(bar));
  return static_cast<std::size_t>(it - kDirectionOffsets.begin());
}

BarType typeOfDirection(std::size_t direction) {
  const Node& d = kDirectionOffsets[direction];
  return static_cast<BarType>(std::abs(d.x) + std::abs(d.y) + std::abs(d.z));
}

LatticeBox::LatticeBox(Node lo, Node hi)
    : origin_{lo.x - 1, lo.y - 1, lo.z - 1}, size_{hi.x - lo.x + 3, hi.y - lo.y + 3, hi.z - lo.z + 3} {
  const double cells = static_cast<double>(size_.x) * size_.y * size_.z;
  if (cells > static_cast<double>(kMaxBoxCells)) {
    throw DataError("the structures span " + std::to_string(hi.x - lo.x + 1) + " x " + std::to_string(hi.y - lo.y + 1) +
                    " x " + std::to_string(hi.z - lo.z + 1) + " lattice nodes; the planner's dense box holds at most " +
                    std::to_string(kMaxBoxCells) + " (docs/formats.md)");
  }
  for (std::size_t d = 0; d < kDirections; ++d) {
    const Node& o = kDirectionOffsets[d];
    offsets_[d] = (static_cast<std::ptrdiff_t>(o.z) * size_.y + o.y) * size_.x + o.x;
  }
}

LatticeBox LatticeBox::around(std::span<const Bar> bars) {
  if (bars.empty()) throw std::invalid_argument("LatticeBox::around: no bars");
  Node lo = bars.front().a;
  Node hi = lo;
  for (const Bar& b : bars) {
    for (const Node& n : {b.a, b.b}) {
      lo = Node{std::min(lo.x, n.x), std::min(lo.y, n.y), std::min(lo.z, n.z)};
      hi = Node{std::max(hi.x, n.x), std::max(hi.y, n.y), std::max(hi.z, n.z)};
    }
  }
  return LatticeBox(lo, hi);
}

bool LatticeBox::contains(const Node& n) const {
  return n.x >= origin_.x && n.y >= origin_.y && n.z >= origin_.z && n.x < origin_.x + size_.x &&
         n.y < origin_.y + size_.y && n.z < origin_.z + size_.z;
}

Node LatticeBox::node(std::size_t cell) const {
  const auto sx = static_cast<std::size_t>(size_.x);
  const auto sy = static_cast<std::size_t>(size_.y);
  return Node{origin_.x + static_cast<int>(cell % sx), origin_.y + static_cast<int>(cell / sx % sy),
              origin_.z + static_cast<int>(cell / (sx * sy))};
}

}  // namespace trussmorph::planning
