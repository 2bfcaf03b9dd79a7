// An independent reference for Algorithm 1, kept only in tests: its own rotations, its own BFS over
// a std::map graph and an exact assignment by dynamic programming over subsets of the smaller side
// (up to 10 elements) or by a Bellman-Ford min-cost flow (larger sides, up to maxSmallerSide).
//   auto best = bruteForceMatch(source, target, 10);   // nullopt: infeasible or too large
//   best->cost, best->rotation, best->dx, best->dy
#pragma once

#include <algorithm>
#include <climits>
#include <cstdint>
#include <map>
#include <optional>
#include <queue>
#include <set>
#include <tuple>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::planning::testing {

struct BruteForceResult {
  long cost = 0;
  std::size_t moving = 0;
  int rotation = 0;
  int dx = 0;
  int dy = 0;
  bool tooLarge = false;
};

// Minimum total cost of assigning every element of the smaller side, by DP over subsets of it.
inline long subsetAssignment(const std::vector<std::vector<long>>& cost) {
  const std::size_t rows = cost.size();
  const std::size_t cols = rows ? cost[0].size() : 0;
  const bool rowsSmall = rows <= cols;
  const std::size_t k = rowsSmall ? rows : cols;
  const std::size_t n = rowsSmall ? cols : rows;
  auto at = [&](std::size_t small, std::size_t large) { return rowsSmall ? cost[small][large] : cost[large][small]; };
  const long inf = LONG_MAX / 4;
  std::vector<long> dp(std::size_t{1} << k, inf);
  dp[0] = 0;
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<long> next = dp;
    for (std::size_t mask = 0; mask < dp.size(); ++mask) {
      if (dp[mask] >= inf) continue;
      for (std::size_t i = 0; i < k; ++i) {
        if (mask & (std::size_t{1} << i)) continue;
        const std::size_t to = mask | (std::size_t{1} << i);
        next[to] = std::min(next[to], dp[mask] + at(i, j));
      }
    }
    dp = std::move(next);
  }
  return dp.back();
}

// Minimum-cost assignment as a min-cost flow: successive shortest paths found by Bellman-Ford
// (queue-based) on the residual graph, an algorithm independent of the production solver.
inline long flowAssignment(const std::vector<std::vector<long>>& cost) {
  const std::size_t rows = cost.size();
  const std::size_t cols = rows ? cost[0].size() : 0;
  const std::size_t source = rows + cols;
  const std::size_t sink = source + 1;
  struct Arc {
    std::size_t to;
    long capacity;
    long cost;
  };
  std::vector<Arc> arcs;
  std::vector<std::vector<std::size_t>> out(sink + 1);
  auto add = [&](std::size_t from, std::size_t to, long c) {
    out[from].push_back(arcs.size());
    arcs.push_back({to, 1, c});
    out[to].push_back(arcs.size());
    arcs.push_back({from, 0, -c});
  };
  for (std::size_t r = 0; r < rows; ++r) add(source, r, 0);
  for (std::size_t c = 0; c < cols; ++c) add(rows + c, sink, 0);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < cols; ++c) add(r, rows + c, cost[r][c]);
  }
  long total = 0;
  for (std::size_t flow = 0; flow < std::min(rows, cols); ++flow) {
    std::vector<long> dist(sink + 1, LONG_MAX);
    std::vector<std::size_t> via(sink + 1, SIZE_MAX);
    std::vector<char> queued(sink + 1, 0);
    std::queue<std::size_t> queue;
    dist[source] = 0;
    queue.push(source);
    while (!queue.empty()) {
      const std::size_t n = queue.front();
      queue.pop();
      queued[n] = 0;
      for (std::size_t a : out[n]) {
        if (arcs[a].capacity == 0 || dist[n] + arcs[a].cost >= dist[arcs[a].to]) continue;
        dist[arcs[a].to] = dist[n] + arcs[a].cost;
        via[arcs[a].to] = a;
        if (!queued[arcs[a].to]) queued[arcs[a].to] = 1, queue.push(arcs[a].to);
      }
    }
    for (std::size_t n = sink; n != source; n = arcs[via[n] ^ 1].to) {
      arcs[via[n]].capacity -= 1;
      arcs[via[n] ^ 1].capacity += 1;
    }
    total += dist[sink];
  }
  return total;
}

inline Node turn(Node n, int quarterTurns) {
  for (int q = 0; q < quarterTurns; ++q) n = Node{-n.y, n.x, n.z};
  return n;
}

inline std::optional<BruteForceResult> bruteForceMatch(const Structure& source, const Structure& target,
                                                       std::size_t maxSmallerSide) {
  const std::set<Bar> sourceSet(source.bars.begin(), source.bars.end());
  int minX = INT_MAX, maxX = INT_MIN, minY = INT_MAX, maxY = INT_MIN;
  for (const Bar& b : source.bars) {
    for (const Node& n : {b.a, b.b}) {
      minX = std::min(minX, n.x), maxX = std::max(maxX, n.x), minY = std::min(minY, n.y), maxY = std::max(maxY, n.y);
    }
  }
  std::optional<BruteForceResult> best;
  bool tooLarge = false;
  for (int q = 0; q < 4; ++q) {
    std::vector<std::pair<Node, Node>> turned;
    int tx = INT_MAX, ty = INT_MAX, wx = INT_MIN, wy = INT_MIN;
    for (const Bar& b : target.bars) turned.emplace_back(turn(b.a, q), turn(b.b, q));
    for (const auto& [p, r] : turned) {
      tx = std::min({tx, p.x, r.x}), ty = std::min({ty, p.y, r.y});
    }
    for (auto& [p, r] : turned) {
      p.x -= tx, p.y -= ty, r.x -= tx, r.y -= ty;
      wx = std::max({wx, p.x, r.x}), wy = std::max({wy, p.y, r.y});
    }
    for (int dx = minX - wx; dx <= maxX; ++dx) {
      for (int dy = minY - wy; dy <= maxY; ++dy) {
        std::set<Bar> placed;
        for (const auto& [p, r] : turned) {
          placed.insert(*makeBar(Node{p.x + dx, p.y + dy, p.z}, Node{r.x + dx, r.y + dy, r.z}));
        }
        std::map<Node, std::vector<Node>> adjacency;
        for (const std::set<Bar>* set : std::initializer_list<const std::set<Bar>*>{&sourceSet, &placed}) {
          for (const Bar& b : *set) adjacency[b.a].push_back(b.b), adjacency[b.b].push_back(b.a);
        }
        auto hops = [&](const Bar& from, const Bar& to) -> long {
          std::map<Node, long> dist{{from.a, 0}, {from.b, 0}};
          std::queue<Node> queue;
          queue.push(from.a), queue.push(from.b);
          while (!queue.empty()) {
            const Node n = queue.front();
            queue.pop();
            for (const Node& m : adjacency[n]) {
              if (!dist.count(m)) dist[m] = dist[n] + 1, queue.push(m);
            }
          }
          long d = LONG_MAX;
          for (const Node& n : {to.a, to.b}) {
            if (dist.count(n)) d = std::min(d, dist[n]);
          }
          return d;
        };
        long cost = 0;
        std::size_t moving = 0;
        bool feasible = true;
        for (BarType type : {BarType::side, BarType::diagonal, BarType::body}) {
          std::vector<Bar> s, t;
          for (const Bar& b : sourceSet) {
            if (typeOf(b) == type && !placed.count(b)) s.push_back(b);
          }
          for (const Bar& b : placed) {
            if (typeOf(b) == type && !sourceSet.count(b)) t.push_back(b);
          }
          if (s.empty() || t.empty()) continue;
          if (std::min(s.size(), t.size()) > maxSmallerSide) {
            tooLarge = true;
            break;
          }
          std::vector<std::vector<long>> matrix(s.size(), std::vector<long>(t.size()));
          for (std::size_t i = 0; i < s.size() && feasible; ++i) {
            for (std::size_t j = 0; j < t.size(); ++j) {
              matrix[i][j] = hops(s[i], t[j]);
              if (matrix[i][j] == LONG_MAX) feasible = false;
            }
          }
          if (!feasible) break;
          cost += std::min(s.size(), t.size()) <= 10 ? subsetAssignment(matrix) : flowAssignment(matrix);
          moving += std::min(s.size(), t.size());
        }
        if (!feasible) continue;
        const BruteForceResult here{cost, moving, 90 * q, dx, dy, false};
        auto key = [](const BruteForceResult& r) { return std::make_tuple(r.cost, r.moving, r.rotation, r.dx, r.dy); };
        if (!best || key(here) < key(*best)) best = here;
      }
    }
  }
  if (tooLarge) return BruteForceResult{0, 0, 0, 0, 0, true};
  return best;
}

}  // namespace trussmorph::planning::testing
