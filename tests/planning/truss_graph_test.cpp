#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include "planning/truss_graph.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

namespace {

// A plain full BFS: sources by node id, bars in incident() order, parents set on discovery.
struct Reference {
  std::vector<int> dist;
  std::vector<std::size_t> parent;
};

Reference plainBfs(const TrussGraph& g, std::vector<std::size_t> from, const std::vector<char>& present) {
  Reference r{std::vector<int>(g.nodeCount(), TrussGraph::unreachable), std::vector<std::size_t>(g.nodeCount(), 0)};
  std::sort(from.begin(), from.end());
  std::deque<std::size_t> queue;
  for (std::size_t s : from) {
    if (r.dist[s] == TrussGraph::unreachable) queue.push_back(s);
    r.dist[s] = 0;
  }
  while (!queue.empty()) {
    const std::size_t u = queue.front();
    queue.pop_front();
    for (const auto& [v, bar] : g.incident(u)) {
      if (!present[bar] || r.dist[v] != TrussGraph::unreachable) continue;
      r.dist[v] = r.dist[u] + 1;
      r.parent[v] = u;
      queue.push_back(v);
    }
  }
  return r;
}

}  // namespace

TEST_CASE("a reused, early-stopping TrussSearch agrees with a plain full BFS") {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const Structure s = testing::randomBarStructure(rng, testing::pick(rng, 2, 30), 3);
    const TrussGraph g(s.bars);
    TrussSearch search(g);
    const int nodes = static_cast<int>(g.nodeCount());
    for (int query = 0; query < 10; ++query) {
      std::vector<char> present(g.barCount());
      for (char& p : present) p = testing::pick(rng, 0, 4) != 0;
      std::vector<std::size_t> from(static_cast<std::size_t>(testing::pick(rng, 1, 3)));
      for (std::size_t& n : from) n = static_cast<std::size_t>(testing::pick(rng, 0, nodes - 1));
      std::vector<std::size_t> to(static_cast<std::size_t>(testing::pick(rng, 0, 3)));
      for (std::size_t& n : to) n = static_cast<std::size_t>(testing::pick(rng, 0, nodes - 1));
      const int maxHops = testing::pick(rng, 0, 1) == 0 ? TrussSearch::unlimited : testing::pick(rng, 0, 4);
      search.run(from, present, to, maxHops);

      const Reference ref = plainBfs(g, from, present);
      std::optional<std::size_t> nearest;
      for (std::size_t t : to) {
        if (ref.dist[t] == TrussGraph::unreachable || ref.dist[t] > maxHops) continue;
        if (!nearest || std::make_pair(ref.dist[t], t) < std::make_pair(ref.dist[*nearest], *nearest)) nearest = t;
      }
      INFO("trial " << trial << " query " << query);
      REQUIRE(search.nearest() == nearest);
      const int settled = nearest ? ref.dist[*nearest] : maxHops;
      for (std::size_t n = 0; n < g.nodeCount(); ++n) {
        if (search.distance(n) != TrussGraph::unreachable) REQUIRE(search.distance(n) == ref.dist[n]);
        if (ref.dist[n] != TrussGraph::unreachable && ref.dist[n] <= settled) REQUIRE(search.distance(n) == ref.dist[n]);
      }
      if (nearest) {
        std::vector<std::size_t> path{*nearest};
        while (ref.dist[path.back()] > 0) path.push_back(ref.parent[path.back()]);
        std::reverse(path.begin(), path.end());
        REQUIRE(search.pathTo(*nearest) == path);
        if (maxHops == TrussSearch::unlimited) REQUIRE(g.shortestPath(from, to, present) == path);
      }
      REQUIRE(g.distances(from, present) == ref.dist);
    }
  }
}
