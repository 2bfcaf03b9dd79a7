// Theorem 2 of the paper, checked independently of any move order: whether some moving element of
// a matching lies on no other element's every shortest path (in the union graph).
//   bool holds = someElementFree(source, matching);   // false: a counterexample
#pragma once

#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "planning/matcher.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning::testing {

// For each moving element i: whether some other moving element j has every shortest path from
// s_j to t_j in G1 u G2 running over s_i's bar (removing the bar lengthens or cuts j's distance).
inline std::vector<char> forcedOnAnotherPath(const Structure& source, const Matching& matching) {
  std::vector<Bar> bars = source.bars;
  std::unordered_set<Bar, BarHash> seen(bars.begin(), bars.end());
  for (const Bar& b : matching.placed.bars) {
    if (seen.insert(b).second) bars.push_back(b);
  }
  const TrussGraph graph(bars);
  std::unordered_map<Bar, std::size_t, BarHash> id;
  for (std::size_t k = 0; k < bars.size(); ++k) id.emplace(bars[k], k);
  auto distance = [&](std::size_t from, std::size_t to, const std::vector<char>& present) {
    const auto [a, b] = graph.ends(from);
    const std::size_t starts[] = {a, b};
    const std::vector<int> d = graph.distances(starts, present);
    const auto [c, e] = graph.ends(to);
    if (d[c] < 0) return d[e];
    if (d[e] < 0) return d[c];
    return std::min(d[c], d[e]);
  };
  std::vector<char> forced(matching.pairs.size(), 0);
  std::vector<char> all(bars.size(), 1);
  for (std::size_t j = 0; j < matching.pairs.size(); ++j) {
    const std::size_t sj = matching.pairs[j].first;
    const std::size_t tj = id.at(matching.placed.bars[matching.pairs[j].second]);
    const int shortest = distance(sj, tj, all);
    for (std::size_t i = 0; i < matching.pairs.size(); ++i) {
      if (i == j || forced[i]) continue;
      std::vector<char> without = all;
      without[matching.pairs[i].first] = 0;
      const int d = distance(sj, tj, without);
      if (d < 0 || d > shortest) forced[i] = 1;
    }
  }
  return forced;
}

}  // namespace trussmorph::planning::testing
