// A truss structure: a named list of distinct bar locations (element i sits at bars[i]).
//   Structure s = fromCubes("box", {{0,0,0}, {1,0,0}});
//   auto report = analyse(s.bars);  // connected? grounded? largest component?
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "planning/lattice.hpp"

namespace trussmorph::planning {

struct Structure {
  std::string name;
  std::vector<Bar> bars;
  bool operator==(const Structure&) const = default;
};

// The 12 sides and 6 face diagonals of the unit cube with min corner c. Face diagonals follow
// the parity rule: the face with min corner f spanning axes i, j gets f -> f+e_i+e_j when
// f.x+f.y+f.z is even, and f+e_i -> f+e_j when odd, so a face shared by two cubes agrees.
std::vector<Bar> cubeBars(const Node& c);

// The union of the cubes' bars, in cube order, each location once.
Structure fromCubes(std::string name, std::span<const Node> cubes);

// Connectivity of a set of bars seen as a graph through shared nodes.
struct Connectivity {
  std::size_t bars = 0;
  std::size_t components = 0;       // 0 for an empty set
  std::size_t largestComponent = 0;  // bars in the largest component
  bool grounded = false;             // some bar touches z = 0
  bool connectedAndGrounded() const { return bars > 0 && components == 1 && grounded; }
};
Connectivity analyse(std::span<const Bar> bars);

// Sorted copy, for set comparisons.
std::vector<Bar> sortedBars(std::span<const Bar> bars);

// Throws DataError naming `origin` when the structure is empty, has a duplicate bar, a node
// below the ground, is disconnected (with the largest component's size) or is not grounded.
void validate(const Structure& structure, const std::string& origin);

}  // namespace trussmorph::planning
