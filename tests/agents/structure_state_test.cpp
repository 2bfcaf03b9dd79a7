#include <catch2/catch.hpp>

#include <random>

#include "agents/structure_state.hpp"
#include "tests/planning/random_structures.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;

namespace {

std::size_t anyOf(std::mt19937_64& rng, std::size_t count) { return static_cast<std::size_t>(rng() % count); }

}  // namespace

// RemovalSeries promises exactly StructureState::problemWithout; compare the two on random
// structures (some disconnected to begin with), removal orders with repeats and absent bars,
// prefixes asked in any order, and lists that are not prefixes.
TEST_CASE("removal series answer as problemWithout does, prefix by prefix", "[structure]") {
  std::mt19937_64 rng(11);
  std::size_t safe = 0;
  std::size_t apart = 0;
  std::size_t otherwise = 0;
  for (int round = 0; round < 300; ++round) {
    planning::Plan plan;
    plan.source = planning::testing::randomBarStructure(rng, 6 + round % 30, 2 + round % 2);
    const planning::Structure extra = planning::testing::randomBarStructure(rng, 4 + round % 7, 3);
    for (const planning::Bar& b : extra.bars) plan.moves.push_back(planning::Move{0, planning::typeOf(b), b, b, {}});
    const BarIndex index(plan);
    std::vector<planning::Bar> present;
    for (std::size_t id = 0; id < index.size(); ++id) {
      if (rng() % 8 != 0) present.push_back(index.bar(id));
    }
    const StructureState state(index, present);
    std::vector<std::size_t> order;
    for (std::size_t k = 0, n = 1 + anyOf(rng, 12); k < n; ++k) order.push_back(anyOf(rng, index.size()));
    RemovalSeries series(state, order);
    for (int ask = 0; ask < 20; ++ask) {
      std::vector<std::size_t> without(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(anyOf(rng, order.size() + 1)));
      if (ask % 7 == 6) without.push_back(anyOf(rng, index.size()));
      std::vector<std::size_t> touching;
      std::vector<std::size_t> nodes;
      for (std::size_t k = anyOf(rng, 4); k > 0; --k) touching.push_back(anyOf(rng, index.size()));
      for (std::size_t k = anyOf(rng, 3); k > 0; --k) nodes.push_back(anyOf(rng, index.nodeCount()));
      const std::string expected = state.problemWithout(without, touching, nodes);
      CHECK(series.problemWithout(without, touching, nodes) == expected);
      if (expected.empty()) {
        ++safe;
      } else if (expected.find("fall apart") != std::string::npos) {
        ++apart;
      } else {
        ++otherwise;
      }
    }
  }
  // The cases cover every kind of answer.
  CHECK(safe > 100);
  CHECK(apart > 100);
  CHECK(otherwise > 100);
}

// problem() looks only at the last change when it found nothing before it; compare it with the
// full pass after random adds and removes (sometimes two changes between questions).
TEST_CASE("problem() after each change answers as the full pass does", "[structure]") {
  std::mt19937_64 rng(5);
  std::size_t sound = 0;
  std::size_t unsound = 0;
  for (int round = 0; round < 200; ++round) {
    planning::Plan plan;
    plan.source = planning::testing::randomDiagonalPolycube(rng, 2 + round % 12, 3);
    // bars elsewhere, some of them out of reach of the structure
    const planning::Structure extra = planning::testing::randomBarStructure(rng, 8, 5);
    for (const planning::Bar& b : extra.bars) plan.moves.push_back(planning::Move{0, planning::typeOf(b), b, b, {}});
    const BarIndex index(plan);
    StructureState state(index, plan.source.bars);
    for (int step = 0; step < 60; ++step) {
      const std::size_t bar = anyOf(rng, index.size());
      if (state.present(bar) && rng() % 4 != 0) {
        state.remove(bar);
      } else {
        state.add(bar);
      }
      if (rng() % 5 == 0) continue;
      const std::string expected = state.problemWithout({}, {}, {});
      CHECK(state.problem() == expected);
      ++(expected.empty() ? sound : unsound);
    }
  }
  CHECK(sound > 1000);
  CHECK(unsound > 1000);
}
