#include "planning/grid_graph.hpp"

namespace trussmorph::planning {

GridGraph::GridGraph(const LatticeBox& box, std::span<const Bar> bars) : GridGraph(box) {
  for (const Bar& b : bars) add(b);
}

void GridGraph::add(std::size_t cell, std::size_t direction) {
  mask_[cell] |= 1U << direction;
  mask_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + box_.offset(direction))] |=
      1U << (kDirections + direction);
}

std::vector<int> GridGraph::distances(std::span<const std::size_t> from) const {
  std::vector<int> dist(mask_.size(), unreachable);
  std::vector<std::size_t> queue;
  for (std::size_t c : from) {
    if (dist[c] == unreachable) dist[c] = 0, queue.push_back(c);
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t u = queue[head];
    forEachNeighbour(u, [&](std::size_t v) {
      if (dist[v] == unreachable) dist[v] = dist[u] + 1, queue.push_back(v);
    });
  }
  return dist;
}

}  // namespace trussmorph::planning
