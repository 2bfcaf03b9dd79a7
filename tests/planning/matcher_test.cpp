#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>

#include "brute_force_matcher.hpp"
#include "planning/builtin.hpp"
#include "planning/generate.hpp"
#include "planning/matchers.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

namespace {

void requireSameMatching(const Matching& a, const Matching& b) {
  REQUIRE(a.cost == b.cost);
  REQUIRE(a.placement == b.placement);
  REQUIRE(a.pairs.size() == b.pairs.size());
  REQUIRE(a.kept == b.kept);
}

}  // namespace

TEST_CASE("every registered matcher's cost and placement equal an independent brute force on random small pairs") {
  std::mt19937_64 rng(2024);
  int compared = 0;
  int infeasible = 0;
  for (int trial = 0; trial < 320; ++trial) {
    const bool body = trial % 4 == 3;
    const Structure source = testing::randomBarStructure(rng, 2 + static_cast<int>(rng() % 8), 2, body);
    const Structure target = testing::randomBarStructure(rng, 2 + static_cast<int>(rng() % 8), 2, body);
    const auto reference = testing::bruteForceMatch(source, target, 12);
    const auto first = match(source, target, matchers().front());
    INFO("trial " << trial);
    for (const MatcherEntry& matcher : matchers()) {
      INFO(matcher.name);
      const auto m = match(source, target, matcher);
      REQUIRE(reference.has_value() == m.has_value());
      if (!reference) continue;
      REQUIRE_FALSE(reference->tooLarge);
      REQUIRE(m->cost == reference->cost);
      REQUIRE(m->placement == Placement{reference->rotation, reference->dx, reference->dy});
      REQUIRE(m->pairs.size() == reference->moving);
      requireSameMatching(*m, *first);
    }
    reference ? ++compared : ++infeasible;
  }
  REQUIRE(compared >= 300);
}

TEST_CASE("the matcher agrees with brute force on random polycubes with random diagonals") {
  std::mt19937_64 rng(77);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Structure source = testing::randomDiagonalPolycube(rng, 1 + static_cast<int>(rng() % 2), 2);
    const Structure target = testing::randomDiagonalPolycube(rng, 1 + static_cast<int>(rng() % 2), 2);
    const auto reference = testing::bruteForceMatch(source, target, 11);
    if (!reference || reference->tooLarge) continue;
    const auto pruned = match(source, target, *findMatcher("pruned"));
    INFO("trial " << trial);
    REQUIRE(pruned);
    REQUIRE(pruned->cost == reference->cost);
    REQUIRE(pruned->placement == Placement{reference->rotation, reference->dx, reference->dy});
    ++compared;
  }
  REQUIRE(compared >= 30);
}

namespace {

// A random connected structure joined with its image under a mirror or a half turn of the plane
// (x -> 2 - x; y -> 2 - y; x <-> y; or both x and y mirrored), so that map is one of its symmetries;
// drawn again until the two halves share a node.
Structure symmetricStructure(std::mt19937_64& rng, int bars, int map) {
  auto image = [&](const Node& n) {
    switch (map) {
      case 0: return Node{2 - n.x, n.y, n.z};
      case 1: return Node{n.x, 2 - n.y, n.z};
      case 2: return Node{n.y, n.x, n.z};
      default: return Node{2 - n.x, 2 - n.y, n.z};
    }
  };
  while (true) {
    const Structure half = testing::randomBarStructure(rng, bars, 2);
    std::set<Node> nodes;
    for (const Bar& b : half.bars) nodes.insert({b.a, b.b});
    if (std::none_of(nodes.begin(), nodes.end(), [&](const Node& n) { return nodes.count(image(n)) > 0; })) continue;
    std::set<Bar> all(half.bars.begin(), half.bars.end());
    for (const Bar& b : half.bars) all.insert(*makeBar(image(b.a), image(b.b)));
    return Structure{"symmetric", {all.begin(), all.end()}};
  }
}

}  // namespace

TEST_CASE("on sources with a mirror or half-turn symmetry the pruned matcher skips symmetric images and agrees with brute force") {
  std::mt19937_64 rng(515);
  int compared = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Structure source = symmetricStructure(rng, 2 + static_cast<int>(rng() % 4), trial % 4);
    const Structure target = trial % 2 == 0 ? symmetricStructure(rng, 2 + static_cast<int>(rng() % 4), (trial / 2) % 4)
                                            : testing::randomBarStructure(rng, 2 + static_cast<int>(rng() % 6), 2);
    const auto reference = testing::bruteForceMatch(source, target, 10);
    const auto pruned = match(source, target, *findMatcher("pruned"));
    INFO("trial " << trial);
    REQUIRE(reference.has_value() == pruned.has_value());
    if (!reference || reference->tooLarge) continue;
    REQUIRE(pruned->cost == reference->cost);
    REQUIRE(pruned->placement == Placement{reference->rotation, reference->dx, reference->dy});
    REQUIRE(pruned->pairs.size() == reference->moving);
    ++compared;
  }
  REQUIRE(compared >= 50);
}

TEST_CASE("the pruned matcher returns the baseline's answer on every built-in pair") {
  const auto names = builtinNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = 0; j < names.size(); ++j) {
      if (i == j) continue;
      const Structure s = *builtinStructure(names[i]);
      const Structure t = *builtinStructure(names[j]);
      const auto pruned = match(s, t, *findMatcher("pruned"));
      const auto baseline = match(s, t, *findMatcher("baseline"));
      INFO(names[i] << " -> " << names[j]);
      REQUIRE(pruned);
      REQUIRE(baseline);
      requireSameMatching(*pruned, *baseline);
      REQUIRE(pruned->stats.evaluated + pruned->stats.pruned == pruned->stats.placements);
      REQUIRE(baseline->stats.evaluated == baseline->stats.placements);
    }
  }
}

TEST_CASE("matching a structure onto itself keeps every bar at zero cost") {
  const Structure g3 = *builtinStructure("G3");
  const auto m = match(g3, g3, *findMatcher("pruned"));
  REQUIRE(m);
  REQUIRE(m->cost == 0);
  REQUIRE(m->kept.size() == g3.bars.size());
  REQUIRE(m->pairs.empty());
  REQUIRE(m->placement == Placement{0, 0, 0});
}

TEST_CASE("leftovers and unbuilt bars account for the size difference per type") {
  const Structure g1 = *builtinStructure("G1");
  const Structure g6 = *builtinStructure("G6");
  const auto down = match(g1, g6, *findMatcher("pruned"));
  REQUIRE(down);
  REQUIRE(down->kept.size() + down->pairs.size() + down->leftovers.size() == g1.bars.size());
  REQUIRE(down->kept.size() + down->pairs.size() + down->unbuilt.size() == g6.bars.size());
  REQUIRE(down->leftovers.size() == 8);  // 52-46 sides + 31-29 diagonals
  const auto up = match(g6, g1, *findMatcher("pruned"));
  REQUIRE(up);
  REQUIRE(up->kept.size() + up->pairs.size() + up->unbuilt.size() == g1.bars.size());
  REQUIRE(up->unbuilt.size() == 8);
}

TEST_CASE("a target with fourfold symmetry on a symmetric source is solved once per class of images, with the baseline's answer") {
  const Structure tower = generateTower(12);
  const Structure column = generateBox(2, 2, 3);
  const auto pruned = match(tower, column, *findMatcher("pruned"));
  const auto baseline = match(tower, column, *findMatcher("baseline"));
  REQUIRE(pruned);
  REQUIRE(baseline);
  requireSameMatching(*pruned, *baseline);
  REQUIRE(pruned->stats.placements == baseline->stats.placements);
  REQUIRE(pruned->stats.evaluated <= pruned->stats.placements / 4);
}
