// Random small structures for property tests: bar-by-bar growth (any lattice bar type, any
// diagonal orientation) and polycubes whose face diagonals are chosen at random.
//   std::mt19937_64 rng(7);
//   Structure s = randomBarStructure(rng, 6, 2);   // 6 bars within a 3x3x3 box
#pragma once

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::planning::testing {

inline int pick(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
}

// A connected, grounded structure of `bars` bars grown from a ground bar, nodes within
// [0, extent]^3; body diagonals only when allowBody.
inline Structure randomBarStructure(std::mt19937_64& rng, int bars, int extent, bool allowBody = false) {
  std::set<Bar> chosen;
  std::vector<Node> nodes;
  const Node start{pick(rng, 0, extent), pick(rng, 0, extent), 0};
  nodes.push_back(start);
  int attempts = 0;
  while (static_cast<int>(chosen.size()) < bars && attempts++ < 10000) {
    const Node from = nodes[static_cast<std::size_t>(pick(rng, 0, static_cast<int>(nodes.size()) - 1))];
    const Node to{from.x + pick(rng, -1, 1), from.y + pick(rng, -1, 1), from.z + pick(rng, -1, 1)};
    if (to.x < 0 || to.y < 0 || to.z < 0 || to.x > extent || to.y > extent || to.z > extent) continue;
    const auto bar = makeBar(from, to);
    if (!bar || (!allowBody && typeOf(*bar) == BarType::body)) continue;
    if (!chosen.insert(*bar).second) continue;
    if (std::find(nodes.begin(), nodes.end(), to) == nodes.end()) nodes.push_back(to);
  }
  Structure s{"random", {chosen.begin(), chosen.end()}};
  std::shuffle(s.bars.begin(), s.bars.end(), rng);
  return s;
}

// A face-connected grounded polycube of `cubes` cubes; each face gets one of its two diagonals at
// random (shared faces once), so orientations do not follow the parity rule.
inline Structure randomDiagonalPolycube(std::mt19937_64& rng, int cubes, int extent) {
  std::set<Node> cells{Node{pick(rng, 0, extent), pick(rng, 0, extent), 0}};
  int attempts = 0;
  while (static_cast<int>(cells.size()) < cubes && attempts++ < 10000) {
    auto it = cells.begin();
    std::advance(it, pick(rng, 0, static_cast<int>(cells.size()) - 1));
    Node next = *it;
    const int axis = pick(rng, 0, 2);
    const int step = pick(rng, 0, 1) == 0 ? -1 : 1;
    (axis == 0 ? next.x : axis == 1 ? next.y : next.z) += step;
    if (next.x < 0 || next.y < 0 || next.z < 0 || next.x > extent || next.y > extent || next.z > extent) continue;
    cells.insert(next);
  }
  std::set<Bar> bars;
  std::set<std::pair<Node, int>> faces;  // (face min corner, normal axis) already given a diagonal
  for (const Node& c : cells) {
    for (const Bar& b : cubeBars(c)) {
      if (typeOf(b) == BarType::side) bars.insert(b);
    }
    for (int normal = 0; normal < 3; ++normal) {
      for (int side = 0; side <= 1; ++side) {
        Node f = c;
        (normal == 0 ? f.x : normal == 1 ? f.y : f.z) += side;
        if (!faces.insert({f, normal}).second) continue;
        const int i = normal == 0 ? 1 : 0;
        const int j = normal == 2 ? 1 : 2;
        auto shifted = [](Node n, int axis) {
          (axis == 0 ? n.x : axis == 1 ? n.y : n.z) += 1;
          return n;
        };
        if (pick(rng, 0, 1) == 0) {
          bars.insert(*makeBar(f, shifted(shifted(f, i), j)));
        } else {
          bars.insert(*makeBar(shifted(f, i), shifted(f, j)));
        }
      }
    }
  }
  Structure s{"polycube", {bars.begin(), bars.end()}};
  std::shuffle(s.bars.begin(), s.bars.end(), rng);
  return s;
}

}  // namespace trussmorph::planning::testing
