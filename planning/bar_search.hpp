// Whether the present bars join two lattice nodes: a breadth-first search from each node, grown
// in turn one node at a time, until the two meet (joined) or one runs out (its side is cut off).
// Near p and q when a short cycle joins them; about twice the smaller side when they are apart.
//   bool joined = joinedByBars(bar.a, bar.b, [&](const Bar& b) { return present.count(b) > 0; });
#pragma once

#include <deque>
#include <unordered_map>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

template <class IsPresent>
bool joinedByBars(const Node& from, const Node& to, IsPresent&& isPresent) {
  std::unordered_map<Node, int, NodeHash> side{{from, 0}, {to, 1}};
  std::deque<Node> frontier[2] = {{from}, {to}};
  for (int s = 0;; s = 1 - s) {
    if (frontier[s].empty()) return false;
    const Node n = frontier[s].front();
    frontier[s].pop_front();
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const Node m{n.x + dx, n.y + dy, n.z + dz};
          const auto bar = makeBar(n, m);
          if (!bar || !isPresent(*bar)) continue;
          const auto [it, fresh] = side.emplace(m, s);
          if (!fresh && it->second != s) return true;
          if (fresh) frontier[s].push_back(m);
        }
      }
    }
  }
}

}  // namespace trussmorph::planning
