#include <catch2/catch.hpp>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/visitors.hpp>
#include <boost/pending/queue.hpp>

#include <algorithm>
#include <optional>
#include <random>
#include <vector>

#include "planning/truss_graph.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

namespace {

// The reference: Boost.Graph's own breadth_first_visit over the present bars, from the sources by
// node id, recording distances and parents on tree edges.
struct Reference {
  std::vector<int> dist;
  std::vector<std::size_t> parent;
};

Reference plainBfs(const TrussGraph& g, std::vector<std::size_t> from, const std::vector<char>& present) {
  Reference r{std::vector<int>(g.nodeCount(), TrussGraph::unreachable), std::vector<std::size_t>(g.nodeCount(), 0)};
  std::sort(from.begin(), from.end());
  from.erase(std::unique(from.begin(), from.end()), from.end());
  for (std::size_t s : from) r.dist[s] = 0;
  std::vector<boost::default_color_type> colour(g.nodeCount(), boost::white_color);
  boost::queue<std::size_t> queue;
  boost::breadth_first_visit(g.present(present), from.begin(), from.end(), queue,
                             boost::make_bfs_visitor(std::make_pair(
                                 boost::record_distances(r.dist.data(), boost::on_tree_edge()),
                                 boost::record_predecessors(r.parent.data(), boost::on_tree_edge()))),
                             colour.data());
  return r;
}

}  // namespace

TEST_CASE("a reused, early-stopping TrussSearch agrees with a plain full BFS") {
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    const Structure s = trussmorph::planning::testing::randomBarStructure(rng, trussmorph::planning::testing::pick(rng, 2, 30), 3);
    const TrussGraph g(s.bars);
    TrussSearch search(g);
    const int nodes = static_cast<int>(g.nodeCount());
    for (int query = 0; query < 10; ++query) {
      std::vector<char> present(g.barCount());
      for (char& p : present) p = trussmorph::planning::testing::pick(rng, 0, 4) != 0;
      std::vector<std::size_t> from(static_cast<std::size_t>(trussmorph::planning::testing::pick(rng, 1, 3)));
      for (std::size_t& n : from) n = static_cast<std::size_t>(trussmorph::planning::testing::pick(rng, 0, nodes - 1));
      std::vector<std::size_t> to(static_cast<std::size_t>(trussmorph::planning::testing::pick(rng, 0, 3)));
      for (std::size_t& n : to) n = static_cast<std::size_t>(trussmorph::planning::testing::pick(rng, 0, nodes - 1));
      const int maxHops = trussmorph::planning::testing::pick(rng, 0, 1) == 0 ? TrussSearch::unlimited : trussmorph::planning::testing::pick(rng, 0, 4);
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
      }
      REQUIRE(g.distances(from, present) == ref.dist);
    }
  }
}

TEST_CASE("bridges are exactly the present bars whose removal disconnects their two ends") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Structure s = trussmorph::planning::testing::randomBarStructure(rng, trussmorph::planning::testing::pick(rng, 1, 40), 3);
    const TrussGraph g(s.bars);
    std::vector<char> present(g.barCount());
    for (char& p : present) p = trussmorph::planning::testing::pick(rng, 0, 5) != 0;
    const std::vector<char> bridge = g.bridges(present);
    INFO("trial " << trial);
    REQUIRE(bridge.size() == g.barCount());
    for (std::size_t bar = 0; bar < g.barCount(); ++bar) {
      std::vector<char> without = present;
      without[bar] = 0;
      const auto [a, b] = g.ends(bar);
      const bool cut = plainBfs(g, {a}, without).dist[b] == TrussGraph::unreachable;
      REQUIRE(static_cast<bool>(bridge[bar]) == (present[bar] && cut));
    }
  }
}
