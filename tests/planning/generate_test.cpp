#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <deque>
#include <random>
#include <set>
#include <unordered_set>
#include <vector>

#include <catch2/catch.hpp>

#include "core/errors.hpp"
#include "planning/generate.hpp"
#include "planning/structure.hpp"

using namespace trussmorph;
using namespace trussmorph::planning;

namespace {

std::size_t countOfType(const std::vector<Bar>& bars, BarType type) {
  return static_cast<std::size_t>(
      std::count_if(bars.begin(), bars.end(), [&](const Bar& b) { return typeOf(b) == type; }));
}

std::set<Node> corners(const Node& c) {
  std::set<Node> result;
  for (int dx = 0; dx <= 1; ++dx) {
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dz = 0; dz <= 1; ++dz) result.insert({c.x + dx, c.y + dy, c.z + dz});
    }
  }
  return result;
}

std::array<Node, 6> faceNeighbours(const Node& c) {
  return {{{c.x - 1, c.y, c.z}, {c.x + 1, c.y, c.z}, {c.x, c.y - 1, c.z},
           {c.x, c.y + 1, c.z}, {c.x, c.y, c.z - 1}, {c.x, c.y, c.z + 1}}};
}

// The face diagonals of cube `c` with both ends among `nodes`.
std::vector<Bar> diagonalsWithin(const Node& c, const std::set<Node>& nodes) {
  std::vector<Bar> result;
  for (const Bar& b : cubeBars(c)) {
    if (typeOf(b) == BarType::diagonal && nodes.count(b.a) && nodes.count(b.b)) result.push_back(b);
  }
  return result;
}

std::vector<Node> someCubes(std::size_t count) {
  std::mt19937 engine(2024);
  std::vector<Node> cubes;
  for (std::size_t i = 0; i < count; ++i) {
    const int x = static_cast<int>(engine() % 101) - 50;
    const int y = static_cast<int>(engine() % 101) - 50;
    const int z = static_cast<int>(engine() % 51);
    cubes.push_back({x, y, z});
  }
  return cubes;
}

bool faceConnected(const std::vector<Node>& cubes) {
  const std::set<Node> all(cubes.begin(), cubes.end());
  std::set<Node> reached{cubes.front()};
  std::deque<Node> queue{cubes.front()};
  while (!queue.empty()) {
    const Node c = queue.front();
    queue.pop_front();
    for (const Node& n : faceNeighbours(c)) {
      if (all.count(n) && reached.insert(n).second) queue.push_back(n);
    }
  }
  return reached.size() == all.size();
}

}  // namespace

TEST_CASE("Every cube has 12 sides and 6 face diagonals, all between its corners") {
  for (const Node& c : someCubes(50)) {
    INFO(toString(c));
    const std::vector<Bar> bars = cubeBars(c);
    CHECK(std::set<Bar>(bars.begin(), bars.end()).size() == 18);
    CHECK(countOfType(bars, BarType::side) == 12);
    CHECK(countOfType(bars, BarType::diagonal) == 6);
    const std::set<Node> own = corners(c);
    for (const Bar& b : bars) CHECK((own.count(b.a) && own.count(b.b)));
  }
}

TEST_CASE("A face shared by two adjacent cubes gets the same diagonal from both cubes") {
  for (const Node& c : someCubes(50)) {
    for (const Node& n : faceNeighbours(c)) {
      INFO(toString(c) << " and " << toString(n));
      std::set<Node> shared;
      const std::set<Node> mine = corners(c);
      const std::set<Node> theirs = corners(n);
      std::set_intersection(mine.begin(), mine.end(), theirs.begin(), theirs.end(),
                            std::inserter(shared, shared.begin()));
      REQUIRE(shared.size() == 4);
      const std::vector<Bar> fromC = diagonalsWithin(c, shared);
      REQUIRE(fromC.size() == 1);
      CHECK(diagonalsWithin(n, shared) == fromC);
    }
  }
}

TEST_CASE("A box's bar counts match the closed-form counts of lattice edges and faces") {
  // The box's nodes form a (W+1)x(D+1)x(H+1) grid. Sides along x: W per grid line, and there are
  // (D+1)(H+1) such lines; likewise along y and z. Every unit face on a grid plane carries exactly
  // one diagonal: planes normal to x are W+1, each with DxH faces; likewise for y and z.
  for (const auto& [w, d, h] : std::vector<std::array<int, 3>>{{1, 1, 1}, {3, 2, 2}, {1, 1, 6}, {5, 4, 3}, {7, 1, 2}}) {
    INFO(w << "x" << d << "x" << h);
    const Structure box = generateBox(w, d, h);
    const std::size_t sides = static_cast<std::size_t>(w * (d + 1) * (h + 1) + (w + 1) * d * (h + 1) + (w + 1) * (d + 1) * h);
    const std::size_t diagonals = static_cast<std::size_t>((w + 1) * d * h + w * (d + 1) * h + w * d * (h + 1));
    CHECK(countOfType(box.bars, BarType::side) == sides);
    CHECK(countOfType(box.bars, BarType::diagonal) == diagonals);
    CHECK(box.bars.size() == sides + diagonals);
    CHECK(box.name == "box-" + std::to_string(w) + "x" + std::to_string(d) + "x" + std::to_string(h));
    CHECK_NOTHROW(validate(box, box.name));
  }
}

TEST_CASE("A tower of height H is the 1x1xH box, named tower-H, with 8H+4 sides and 5H+1 diagonals") {
  for (int h : {1, 2, 6, 40}) {
    const Structure tower = generateTower(h);
    CHECK(tower.name == "tower-" + std::to_string(h));
    CHECK(tower.bars == generateBox(1, 1, h).bars);
    CHECK(countOfType(tower.bars, BarType::side) == static_cast<std::size_t>(8 * h + 4));
    CHECK(countOfType(tower.bars, BarType::diagonal) == static_cast<std::size_t>(5 * h + 1));
  }
}

TEST_CASE("Non-positive and oversized generator sizes are usage errors with a clear message") {
  CHECK_THROWS_WITH(generateBox(0, 2, 2), Catch::Contains("box-0x2x2") && Catch::Contains("positive"));
  CHECK_THROWS_AS(generateBox(2, -1, 2), UsageError);
  CHECK_THROWS_AS(generateBox(2, 2, 0), UsageError);
  CHECK_THROWS_WITH(generateTower(0), Catch::Contains("tower-0") && Catch::Contains("positive"));
  CHECK_THROWS_WITH(generateRandomPolycube(0, 1), Catch::Contains("positive"));
  CHECK_THROWS_AS(generateRandomPolycube(-3, 1), UsageError);
  CHECK_THROWS_WITH(generateBox(1000, 1000, 2), Catch::Contains("limit"));
  CHECK_THROWS_AS(generateBox(INT_MAX, INT_MAX, INT_MAX), UsageError);
  CHECK_THROWS_AS(generateRandomPolycube(INT_MAX, 1), UsageError);
}

TEST_CASE("A random polycube of N cubes is N distinct face-connected cubes grown from the origin") {
  for (const auto& [n, seed] : std::vector<std::pair<int, std::uint64_t>>{{1, 0}, {2, 5}, {40, 7}, {300, 11}}) {
    INFO(n << " cubes, seed " << seed);
    const std::vector<Node> cubes = randomPolycubeCubes(n, seed);
    REQUIRE(cubes.size() == static_cast<std::size_t>(n));
    CHECK(cubes.front() == Node{0, 0, 0});
    CHECK(std::set<Node>(cubes.begin(), cubes.end()).size() == cubes.size());
    CHECK(std::all_of(cubes.begin(), cubes.end(), [](const Node& c) { return c.z >= 0; }));
    CHECK(faceConnected(cubes));

    const Structure s = generateRandomPolycube(n, seed);
    CHECK(s.name == "random-" + std::to_string(n) + "-s" + std::to_string(seed));
    CHECK(s.bars == fromCubes(s.name, cubes).bars);
    CHECK_NOTHROW(validate(s, s.name));
    const Connectivity c = analyse(s.bars);
    CHECK(c.connectedAndGrounded());
  }
}

TEST_CASE("The same seed gives the same bars, and different seeds usually give different structures") {
  CHECK(generateRandomPolycube(40, 7).bars == generateRandomPolycube(40, 7).bars);
  std::set<std::vector<Bar>> distinct;
  for (std::uint64_t seed = 0; seed < 10; ++seed) distinct.insert(sortedBars(generateRandomPolycube(40, seed).bars));
  CHECK(distinct.size() >= 9);
}

TEST_CASE("The generators reach 10,000-bar structures that are valid") {
  const Structure random = generateRandomPolycube(1600, 99);
  const Structure box = generateBox(20, 20, 5);
  CHECK(random.bars.size() >= 10'000);
  CHECK(box.bars.size() >= 10'000);
  CHECK_NOTHROW(validate(random, random.name));
  CHECK_NOTHROW(validate(box, box.name));
}
