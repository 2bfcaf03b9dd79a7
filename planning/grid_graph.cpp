#include "planning/grid_graph.hpp"

#include "planning/bfs_distances.hpp"

namespace trussmorph::planning {

GridGraph::GridGraph(const LatticeBox& box, std::span<const Bar> bars) : GridGraph(box) {
  for (const Bar& b : bars) add(b);
}

GridGraph GridGraph::filled(const LatticeBox& box) {
  GridGraph g(box);
  const Node lo = box.lo();
  const Node hi = box.hi();
  auto inside = [&](const Node& n) {
    return n.x >= lo.x && n.x <= hi.x && n.y >= lo.y && n.y <= hi.y && n.z >= lo.z && n.z <= hi.z;
  };
  for (int z = lo.z; z <= hi.z; ++z) {
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) {
        const Node n{x, y, z};
        for (std::size_t d = 0; d < kDirections; ++d) {
          const Node& o = kDirectionOffsets[d];
          if (inside(Node{x + o.x, y + o.y, z + o.z})) g.add(box.cell(n), d);
        }
      }
    }
  }
  return g;
}

void GridGraph::add(std::size_t cell, std::size_t direction) {
  mask_[cell] |= 1U << direction;
  mask_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + box_.offset(direction))] |=
      1U << (kDirections + direction);
}

std::vector<int> GridGraph::distances(std::span<const std::size_t> from) const {
  return bfsDistances(*this, mask_.size(), from);
}

}  // namespace trussmorph::planning
