// Generated structures for tests, benchmarks and sweeps: boxes, towers, random grounded polycubes.
//   Structure b = generateBox(3, 2, 2);                  // 3x2x2 cubes
//   Structure r = generateRandomPolycube(40, 7);          // 40 cubes, seed 7: same seed, same bars
#pragma once

#include <cstdint>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::planning {

// Generated structures have at most this many cubes (a large box has about 6 bars per cube;
// docs/formats.md).
inline constexpr int kMaxGeneratedCubes = 1'000'000;

// Names "box-WxDxH", "tower-H", "random-N-sS". Non-positive sizes and more than
// kMaxGeneratedCubes cubes throw UsageError.
Structure generateBox(int width, int depth, int height);  // cubes at min corners [0,W)x[0,D)x[0,H)
Structure generateTower(int height);                      // a 1x1xH box
// A face-connected set of `cubes` unit cubes with at least one on the ground, grown at random
// from a seed with a generator of our own (std::mt19937_64 only), so files do not depend on the
// standard library's distributions.
Structure generateRandomPolycube(int cubes, std::uint64_t seed);
// The cube corners behind generateRandomPolycube, in growth order from (0,0,0).
std::vector<Node> randomPolycubeCubes(int cubes, std::uint64_t seed);

}  // namespace trussmorph::planning
