#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "planning/bar_search.hpp"
#include "planning/truss_graph.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

TEST_CASE("two nodes are joined by bars exactly when a plain BFS over the other bars links them") {
  std::mt19937_64 rng(12);
  int joined = 0;
  int apart = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Structure s = testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 16), 3, trial % 2 == 0);
    const Bar cut = s.bars[rng() % s.bars.size()];
    std::set<Bar> present(s.bars.begin(), s.bars.end());
    present.erase(cut);
    std::vector<char> mask(s.bars.size(), 1);
    for (std::size_t b = 0; b < s.bars.size(); ++b) mask[b] = s.bars[b] != cut;
    const TrussGraph graph(s.bars);
    const auto dist = graph.distances(std::vector{*graph.nodeId(cut.a)}, mask);
    const bool expected = dist[*graph.nodeId(cut.b)] != TrussGraph::unreachable;
    INFO("trial " << trial << ", without " << toString(cut));
    REQUIRE(joinedByBars(cut.a, cut.b, [&](const Bar& b) { return present.count(b) > 0; }) == expected);
    (expected ? joined : apart) += 1;
  }
  REQUIRE(joined > 30);
  REQUIRE(apart > 30);
}
