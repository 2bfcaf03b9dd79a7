#include "planning/placement.hpp"

#include <algorithm>
#include <limits>

#include "core/errors.hpp"

namespace trussmorph::planning {

Node rotateZ(const Node& n, int rotationDeg) {
  switch (((rotationDeg % 360) + 360) % 360) {
    case 0: return n;
    case 90: return Node{-n.y, n.x, n.z};
    case 180: return Node{-n.x, -n.y, n.z};
    case 270: return Node{n.y, -n.x, n.z};
    default: throw DataError("rotation " + std::to_string(rotationDeg) + " is not a multiple of 90 degrees");
  }
}

Structure place(const Structure& target, const Placement& placement) {
  Structure placed{target.name, {}};
  placed.bars.reserve(target.bars.size());
  int minX = std::numeric_limits<int>::max();
  int minY = std::numeric_limits<int>::max();
  for (const Bar& b : target.bars) {
    for (const Node& n : {rotateZ(b.a, placement.rotationDeg), rotateZ(b.b, placement.rotationDeg)}) {
      minX = std::min(minX, n.x);
      minY = std::min(minY, n.y);
    }
  }
  for (const Bar& b : target.bars) {
    auto shift = [&](const Node& n) {
      const Node r = rotateZ(n, placement.rotationDeg);
      return Node{r.x - minX + placement.dx, r.y - minY + placement.dy, r.z};
    };
    placed.bars.push_back(*makeBar(shift(b.a), shift(b.b)));
  }
  return placed;
}

}  // namespace trussmorph::planning
