// Placement of the target over the source: a rotation about z, then a shift in x and y.
//   Placement p{90, 2, -1};
//   Structure placed = place(target, p);  // rotated, cornered at x = y = 0, then shifted
#pragma once

#include "planning/structure.hpp"

namespace trussmorph::planning {

struct Placement {
  int rotationDeg = 0;  // 0, 90, 180 or 270, counter-clockwise about +z
  int dx = 0;
  int dy = 0;
  bool operator==(const Placement&) const = default;
};

// Rotates every node about the z axis by a multiple of 90 degrees.
Node rotateZ(const Node& n, int rotationDeg);
// The structure rotated, translated so its min x and min y are 0, then shifted by (dx, dy).
Structure place(const Structure& target, const Placement& placement);

}  // namespace trussmorph::planning
