#include "planning/generate.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/errors.hpp"

namespace trussmorph::planning {

namespace {

void checkCubeCount(const std::string& name, double cubes) {
  if (cubes > kMaxGeneratedCubes) throw UsageError(name + ": more than the limit of " + std::to_string(kMaxGeneratedCubes) + " cubes");
}

Structure box(std::string name, int width, int depth, int height) {
  if (width <= 0 || depth <= 0 || height <= 0) throw UsageError(name + ": sizes must be positive");
  checkCubeCount(name, static_cast<double>(width) * depth * height);
  std::vector<Node> cubes;
  cubes.reserve(static_cast<std::size_t>(width) * depth * height);
  for (int z = 0; z < height; ++z) {
    for (int y = 0; y < depth; ++y) {
      for (int x = 0; x < width; ++x) cubes.push_back({x, y, z});
    }
  }
  return fromCubes(std::move(name), cubes);
}

// A uniform index below n from raw 64-bit outputs: the 2^64 mod n lowest values are rejected so
// the modulo is unbiased. Depends only on the mt19937_64 sequence, which the standard fixes.
std::size_t randomIndex(std::mt19937_64& engine, std::size_t n) {
  const std::uint64_t bound = n;
  const std::uint64_t rejectBelow = (0 - bound) % bound;  // 2^64 mod n
  std::uint64_t raw = engine();
  while (raw < rejectBelow) raw = engine();
  return static_cast<std::size_t>(raw % bound);
}

std::array<Node, 6> faceNeighbours(const Node& c) {
  return {{{c.x - 1, c.y, c.z}, {c.x + 1, c.y, c.z}, {c.x, c.y - 1, c.z},
           {c.x, c.y + 1, c.z}, {c.x, c.y, c.z - 1}, {c.x, c.y, c.z + 1}}};
}

}  // namespace

Structure generateBox(int width, int depth, int height) {
  return box("box-" + std::to_string(width) + "x" + std::to_string(depth) + "x" + std::to_string(height), width,
             depth, height);
}

Structure generateTower(int height) { return box("tower-" + std::to_string(height), 1, 1, height); }

std::vector<Node> randomPolycubeCubes(int cubes, std::uint64_t seed) {
  if (cubes <= 0) throw UsageError("random polycube: the number of cubes must be positive, got " + std::to_string(cubes));
  checkCubeCount("random polycube", cubes);
  std::mt19937_64 engine(seed);
  std::vector<Node> grown{{0, 0, 0}};
  grown.reserve(static_cast<std::size_t>(cubes));
  std::unordered_set<Node, NodeHash> occupied{grown.front()};  // membership only, never iterated
  std::vector<Node> candidates;  // free face-neighbours with z >= 0, kept sorted
  const auto addCandidatesAround = [&](const Node& c) {
    for (const Node& n : faceNeighbours(c)) {
      if (n.z < 0 || occupied.count(n)) continue;
      const auto at = std::lower_bound(candidates.begin(), candidates.end(), n);
      if (at == candidates.end() || *at != n) candidates.insert(at, n);
    }
  };
  addCandidatesAround(grown.front());
  while (grown.size() < static_cast<std::size_t>(cubes)) {
    const auto at = candidates.begin() + static_cast<std::ptrdiff_t>(randomIndex(engine, candidates.size()));
    const Node next = *at;
    candidates.erase(at);
    occupied.insert(next);
    grown.push_back(next);
    addCandidatesAround(next);
  }
  return grown;
}

Structure generateRandomPolycube(int cubes, std::uint64_t seed) {
  return fromCubes("random-" + std::to_string(cubes) + "-s" + std::to_string(seed), randomPolycubeCubes(cubes, seed));
}

}  // namespace trussmorph::planning
