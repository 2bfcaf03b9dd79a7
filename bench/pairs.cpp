#include "bench/pairs.hpp"

#include <array>
#include <stdexcept>

#include "planning/builtin.hpp"
#include "planning/generate.hpp"

namespace trussmorph::bench {

namespace {

// Per size class: two boxes with the same number of cubes, a tower height (its target is a
// 2x2 column with as many cubes) and a random cube count (about 9 bars per cube).
struct SizeClass {
  int nominal;
  std::array<int, 3> boxFrom;
  std::array<int, 3> boxTo;
  int tower;
  int randomCubes;
};

constexpr std::array<SizeClass, 5> kClasses{{
    {100, {4, 2, 1}, {2, 2, 2}, 8, 10},
    {300, {6, 4, 1}, {4, 3, 2}, 24, 30},
    {1000, {8, 8, 2}, {8, 4, 4}, 80, 110},
    {3000, {16, 12, 2}, {8, 8, 6}, 240, 340},
    {10000, {24, 16, 4}, {16, 16, 6}, 768, 1150},
}};

planning::Structure box(const std::array<int, 3>& size) { return planning::generateBox(size[0], size[1], size[2]); }

}  // namespace

std::string BenchPair::name() const { return source.name + "->" + target.name; }
std::size_t BenchPair::bars() const { return source.bars.size(); }

std::vector<int> nominalSizes() {
  std::vector<int> sizes;
  for (const SizeClass& c : kClasses) sizes.push_back(c.nominal);
  return sizes;
}

std::vector<BenchPair> benchPairs(int nominalBars) {
  for (const SizeClass& c : kClasses) {
    if (c.nominal != nominalBars) continue;
    return {
        {"box", c.nominal, box(c.boxFrom), box(c.boxTo)},
        {"tower", c.nominal, planning::generateTower(c.tower), planning::generateBox(2, 2, c.tower / 4)},
        {"random", c.nominal, planning::generateRandomPolycube(c.randomCubes, 1),
         planning::generateRandomPolycube(c.randomCubes, 2)},
    };
  }
  throw std::invalid_argument("benchPairs: no size class of " + std::to_string(nominalBars) + " bars");
}

std::vector<BenchPair> builtinPairs() {
  const std::vector<std::string> names = planning::builtinNames();
  std::vector<BenchPair> pairs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      pairs.push_back({"builtin", 0, *planning::builtinStructure(names[i]), *planning::builtinStructure(names[j])});
    }
  }
  return pairs;
}

}  // namespace trussmorph::bench
