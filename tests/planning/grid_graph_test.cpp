#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "planning/grid_graph.hpp"
#include "planning/truss_graph.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

TEST_CASE("every bar has one of the 13 directions, and the direction gives its type") {
  std::set<std::size_t> seen;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const auto bar = makeBar({5, 5, 5}, {5 + dx, 5 + dy, 5 + dz});
        if (!bar) continue;
        const std::size_t d = directionOf(*bar);
        const Node& o = kDirectionOffsets[d];
        REQUIRE(Node{bar->a.x + o.x, bar->a.y + o.y, bar->a.z + o.z} == bar->b);
        REQUIRE(typeOfDirection(d) == typeOf(*bar));
        seen.insert(d);
      }
    }
  }
  REQUIRE(seen.size() == kDirections);
}

TEST_CASE("a lattice box numbers its cells one to one, with a padding cell round every node") {
  const LatticeBox box(Node{-2, 1, 0}, Node{3, 4, 2});
  std::set<std::size_t> cells;
  for (int x = -3; x <= 4; ++x) {
    for (int y = 0; y <= 5; ++y) {
      for (int z = -1; z <= 3; ++z) {
        const Node n{x, y, z};
        REQUIRE(box.contains(n));
        REQUIRE(box.node(box.cell(n)) == n);
        cells.insert(box.cell(n));
      }
    }
  }
  REQUIRE(cells.size() == box.cells());
  REQUIRE(box.lo() == Node{-2, 1, 0});
  REQUIRE(box.hi() == Node{3, 4, 2});
  REQUIRE_FALSE(box.contains(Node{5, 0, 0}));
}

TEST_CASE("grid graph hop distances equal the truss graph's on random structures") {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Structure s = testing::randomBarStructure(rng, 4 + static_cast<int>(rng() % 20), 3, trial % 2 == 0);
    const TrussGraph reference(s.bars);
    const LatticeBox box = LatticeBox::around(s.bars);
    const GridGraph grid(box, s.bars);
    const Node start = s.bars[rng() % s.bars.size()].a;
    const std::vector<int> expected = reference.distances(std::vector{*reference.nodeId(start)});
    const std::vector<int> got = grid.distances(std::vector{box.cell(start)});
    INFO("trial " << trial);
    for (std::size_t id = 0; id < reference.nodeCount(); ++id) REQUIRE(got[box.cell(reference.node(id))] == expected[id]);
  }
}
