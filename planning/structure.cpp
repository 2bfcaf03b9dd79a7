#include "planning/structure.hpp"

#include <algorithm>
#include <boost/pending/disjoint_sets.hpp>
#include <array>
#include <unordered_map>
#include <unordered_set>

#include "core/errors.hpp"

namespace trussmorph::planning {

namespace {

Node offset(Node n, int axis, int amount) {
  if (axis == 0) n.x += amount;
  if (axis == 1) n.y += amount;
  if (axis == 2) n.z += amount;
  return n;
}

Bar mustBar(Node p, Node q) { return *makeBar(p, q); }

}  // namespace

std::vector<Bar> cubeBars(const Node& c) {
  std::vector<Bar> bars;
  bars.reserve(18);
  // 12 sides: for each axis, the 4 edges parallel to it.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    for (int du = 0; du <= 1; ++du) {
      for (int dv = 0; dv <= 1; ++dv) {
        const Node start = offset(offset(c, u, du), v, dv);
        bars.push_back(mustBar(start, offset(start, axis, 1)));
      }
    }
  }
  // 6 faces: for each normal axis, the low and the high face.
  for (int normal = 0; normal < 3; ++normal) {
    const int i = std::min((normal + 1) % 3, (normal + 2) % 3);
    const int j = std::max((normal + 1) % 3, (normal + 2) % 3);
    for (int side = 0; side <= 1; ++side) {
      const Node f = offset(c, normal, side);
      if ((f.x + f.y + f.z) % 2 == 0) {
        bars.push_back(mustBar(f, offset(offset(f, i, 1), j, 1)));
      } else {
        bars.push_back(mustBar(offset(f, i, 1), offset(f, j, 1)));
      }
    }
  }
  return bars;
}

Structure fromCubes(std::string name, std::span<const Node> cubes) {
  Structure s{std::move(name), {}};
  std::unordered_set<Bar, BarHash> seen;
  for (const Node& c : cubes) {
    for (const Bar& b : cubeBars(c)) {
      if (seen.insert(b).second) s.bars.push_back(b);
    }
  }
  return s;
}

Connectivity analyse(std::span<const Bar> bars) {
  Connectivity result;
  result.bars = bars.size();
  if (bars.empty()) return result;
  std::unordered_map<Node, std::size_t, NodeHash> ids;
  ids.reserve(bars.size() * 2);
  auto id = [&](const Node& n) { return ids.try_emplace(n, ids.size()).first->second; };
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(bars.size());
  for (const Bar& b : bars) {
    const std::size_t ia = id(b.a);
    const std::size_t ib = id(b.b);
    edges.emplace_back(ia, ib);
    result.grounded = result.grounded || touchesGround(b);
  }
  std::vector<std::size_t> rank(ids.size());
  std::vector<std::size_t> parent(ids.size());
  boost::disjoint_sets<std::size_t*, std::size_t*> sets(rank.data(), parent.data());
  for (std::size_t n = 0; n < ids.size(); ++n) sets.make_set(n);
  for (const auto& [a, b] : edges) sets.union_set(a, b);
  std::unordered_map<std::size_t, std::size_t> barsPerRoot;
  for (const auto& [a, b] : edges) {
    (void)b;
    ++barsPerRoot[sets.find_set(a)];
  }
  result.components = barsPerRoot.size();
  for (const auto& [root, count] : barsPerRoot) {
    (void)root;
    result.largestComponent = std::max(result.largestComponent, count);
  }
  return result;
}

std::vector<Bar> sortedBars(std::span<const Bar> bars) {
  std::vector<Bar> sorted(bars.begin(), bars.end());
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

void validate(const Structure& structure, const std::string& origin) {
  if (structure.bars.empty()) throw DataError(origin + ": structure has no bars");
  std::unordered_map<Bar, std::size_t, BarHash> firstIndex;
  for (std::size_t i = 0; i < structure.bars.size(); ++i) {
    const Bar& b = structure.bars[i];
    if (b.a.z < 0 || b.b.z < 0) {
      throw DataError(origin + ": bar " + std::to_string(i) + " " + toString(b) + ": node below the ground (z < 0)");
    }
    const auto [it, inserted] = firstIndex.try_emplace(b, i);
    if (!inserted) {
      throw DataError(origin + ": bar " + std::to_string(i) + " " + toString(b) + ": duplicate of bar " +
                      std::to_string(it->second));
    }
  }
  const Connectivity c = analyse(structure.bars);
  if (c.components != 1) {
    throw DataError(origin + ": structure is disconnected: " + std::to_string(c.components) +
                    " components, the largest has " + std::to_string(c.largestComponent) + " of " +
                    std::to_string(c.bars) + " bars");
  }
  if (!c.grounded) throw DataError(origin + ": structure is not grounded: no bar touches z = 0");
}

}  // namespace trussmorph::planning
